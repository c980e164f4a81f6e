// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The protocol of RBFKNNDenoise (see there): the shapes normalised to the unit sphere,
 * their Poisson-disk samples by sample elimination, the noise draws, and the metrics
 * (Chamfer and point-to-mesh distances), on nanoflann kd-trees and vtkSMPTools.
 */
#ifndef RBFKNNDenoiseProtocol_h
#define RBFKNNDenoiseProtocol_h

#include "RBFKNNNanoflannCloud.h"

#include "vtkSmartPointer.h"

#include <nanoflann.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkStaticCellLocator;

namespace rbfknn
{
namespace denoise
{
using Cloud = std::vector<double>; // x, y, z of each point

/// splitmix64: turns (seed, mesh, N, s) into well-spread seeds.
std::uint64_t Mix(std::uint64_t x);

/// FNV-1a of the mesh's file name, so a shape's draws do not depend on its position in
/// the command line.
std::uint64_t NameHash(const std::string& name);

#if NANOFLANN_VERSION >= 0x150
using Match = nanoflann::ResultItem<std::uint32_t, double>;
using SearchParameters = nanoflann::SearchParameters;
#else
using Match = std::pair<std::uint32_t, double>;
using SearchParameters = nanoflann::SearchParams;
#endif

/// A nanoflann kd-tree over a cloud (which must outlive it); its queries are const and
/// thread-safe.
class Tree
{
public:
  explicit Tree(const Cloud& xyz)
    : Points{ xyz.data(), xyz.size() / 3 }
    , Index(3, this->Points, nanoflann::KDTreeSingleIndexAdaptorParams(10))
  {
#if NANOFLANN_VERSION < 0x150
    this->Index.buildIndex();
#endif
  }
  /// The nearest point's index; its squared distance in d2.
  std::uint32_t Nearest(const double x[3], double& d2) const
  {
    std::uint32_t id = 0;
    d2 = std::numeric_limits<double>::infinity();
    this->Index.knnSearch(x, 1, &id, &d2);
    return id;
  }
  /// The points within sqrt(r2) of x, in no particular order.
  void Within(const double x[3], double r2, std::vector<Match>& out) const
  {
    out.clear();
    SearchParameters parameters;
    parameters.sorted = false;
    this->Index.radiusSearch(x, r2, out, parameters);
  }
  /// The squared distance to the k-th nearest point (k counts x itself when in the cloud).
  double KthDistance2(
    const double x[3], size_t k, std::vector<std::uint32_t>& ids, std::vector<double>& d2) const
  {
    ids.resize(k);
    d2.resize(k);
    const size_t found = this->Index.knnSearch(x, k, ids.data(), d2.data());
    return found == k ? d2[k - 1] : std::numeric_limits<double>::infinity();
  }

private:
  NanoflannCloud Points;
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, NanoflannCloud>,
    NanoflannCloud, 3, std::uint32_t>
    Index;
};

/// A mesh normalised to the unit sphere: its triangles (9 doubles each), their total
/// area, and a cell locator over them for the output-to-mesh distances.
struct Surface
{
  std::string Name;
  std::vector<double> Triangles;
  double Area = 0.0;
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  size_t Size() const { return this->Triangles.size() / 9; }
};

/// The mesh at `path` (OBJ or PLY) normalised to the unit sphere: the centre of its
/// vertices' bounding box at the origin, the farthest vertex at distance 1; non-triangles
/// and degenerate triangles left out. Size() == 0 when unusable.
Surface LoadSurface(const std::string& path);

/**
 * Exactly n Poisson-disk points on the surface by sample elimination (Yuksel 2015):
 * `oversample` x n points uniform by area, each weighted by its neighbours closer than
 * 2 r_max, w = (1 - d / (2 r_max))^8, where r_max = sqrt(A / (2 sqrt(3) n)) is the disk
 * radius of the densest packing of n disks on the area A; distances below 2 r_min,
 * r_min = 0.65 r_max (1 - (n / m)^1.5), count as 2 r_min (the paper's weight limiting).
 * The heaviest point goes first and its neighbours lose its weight on them, until n
 * remain.
 */
Cloud PoissonSample(const Surface& s, size_t n, std::uint64_t seed, size_t oversample = 6);

/// The cloud plus Gaussian noise of standard deviation sigma on every coordinate.
Cloud AddNoise(const Cloud& clean, double sigma, std::uint64_t seed);

struct Score
{
  double CD = std::numeric_limits<double>::quiet_NaN();
  double P2M = std::numeric_limits<double>::quiet_NaN();
};

/// The mean of f(i) over [0, n): computed by the threads into slots, summed in order so
/// the result does not depend on the thread count.
double ParallelMean(size_t n, const std::function<double(size_t)>& f);

/// CD and P2M (x 1e4) of `out` against the clean sample and the surface.
Score Evaluate(const Cloud& out, const Cloud& clean, const Tree& cleanTree, const Surface& s);
} // namespace denoise
} // namespace rbfknn

#endif
