// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * RBFKNN's quality benchmark: how close vtkRBFKNNSmoothFilter brings noisy samples of
 * known surfaces to the truth, for each MappingMode and OutlierMode.
 *
 *   RBFKNNQuality [--points 40000] [--repeats 3] [--seed 1] [--normals-only]
 *                 [--features-only] [--surface NAME] [mesh.ply ...]
 *
 * Surfaces (triangle meshes; each is sampled uniformly by area):
 * - Bracket: an L-shaped extruded block, sharp convex and concave edges;
 * - Block: a box with one vertical edge chamfered, 90- and 45-degree creases and
 *   corners where three faces meet;
 * - Cylinder: a capped cylinder, curved sides and sharp circular rims;
 * - Bumps: a unit sphere with a fine radial ripple (0.05 sin 12x sin 12y sin 12z);
 * - every PLY mesh given (with faces), e.g. ../shared/data/bun_zipper.ply.
 * Each gets two noisy clouds of --points points: "noise", Gaussian noise of 0.5% of
 * the bounding-box diagonal on every coordinate; "noise+outliers", the same with 1%
 * of the points replaced by points uniform in the bounding box.
 *
 * For each cloud, each mode pair and 1 and 4 iterations (all other parameters at
 * their defaults) it prints, relative to the noisy input's: RMS (the root mean square
 * distance from the output points to the true surface), near creases (the same RMS over
 * the output points within 1% of the diagonal of a sharp edge: an edge of the mesh whose
 * faces' normals differ by more than 30 degrees), coverage (the mean distance
 * from 100,000 other true-surface samples to the nearest output point; it grows when
 * points clump and leave gaps), and the points removed, split into outliers and true
 * points; plus the run time (median of --repeats). It ends with the targets of the
 * tangent-plane mode and whether each holds on every surface. Then the normals table
 * (--normals-only: that alone) and the FeaturePreserving table (--features-only: that
 * alone): TangentPlane with and without FeaturePreserving, 1 and 4 iterations, the RMS
 * near the creases and everywhere in % of the diagonal, coverage and time, and the
 * option's targets. --surface NAME keeps one of the built-in surfaces.
 */
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkFeatureEdges.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkLinearExtrusionFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPCANormalEstimation.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleFilter.h"
#include "vtkVersion.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

vtkSmartPointer<vtkPolyData> Triangulate(vtkAlgorithmOutput* port)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(port);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  return triangles->GetOutput();
}

/// A polygonal profile in the plane z = 0 extruded by `height`, capped.
vtkSmartPointer<vtkPolyData> Prism(const std::vector<std::array<double, 2>>& profile, double height)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(static_cast<int>(profile.size()));
  for (const auto& p : profile)
  {
    polys->InsertCellPoint(points->InsertNextPoint(p[0], p[1], 0.0));
  }
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetPolys(polys);
  vtkNew<vtkLinearExtrusionFilter> extrude;
  extrude->SetInputData(outline);
  extrude->SetExtrusionTypeToVectorExtrusion();
  extrude->SetVector(0, 0, height);
  extrude->CappingOn();
  return Triangulate(extrude->GetOutputPort());
}

/// An L-shaped profile (2 x 2 with a 1 x 1 notch) extruded by 1.5.
vtkSmartPointer<vtkPolyData> Bracket()
{
  return Prism({ { 0, 0 }, { 2, 0 }, { 2, 0.8 }, { 0.8, 0.8 }, { 0.8, 2 }, { 0, 2 } }, 1.5);
}

/// A CAD-like block: a 2 x 2 x 1 box with one vertical edge chamfered at 45 degrees
/// (so 90- and 45-degree creases, and corners where three faces meet).
vtkSmartPointer<vtkPolyData> Block()
{
  return Prism({ { 0, 0 }, { 2, 0 }, { 2, 1.2 }, { 1.2, 2 }, { 0, 2 } }, 1.0);
}

vtkSmartPointer<vtkPolyData> Cylinder()
{
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(1.0);
  cylinder->SetHeight(2.5);
  cylinder->SetResolution(512);
  cylinder->CappingOn();
  return Triangulate(cylinder->GetOutputPort());
}

/// A unit sphere with a ripple of about 0.5 wavelength and 0.05 amplitude.
vtkSmartPointer<vtkPolyData> Bumps()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(512);
  sphere->SetPhiResolution(512);
  auto mesh = Triangulate(sphere->GetOutputPort());
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    const double r = 1.0 + 0.05 * std::sin(12 * x[0]) * std::sin(12 * x[1]) * std::sin(12 * x[2]);
    points->SetPoint(i, r * x[0], r * x[1], r * x[2]);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  if (!std::ifstream(path))
  {
    return nullptr;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  if (mesh->GetNumberOfPolys() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(copy);
  triangles->Update();
  return triangles->GetOutput();
}

/// n points uniform by area on the mesh's triangles; with `normals`, also the unit
/// normal of each point's triangle.
std::vector<double> Sample(
  vtkPolyData* mesh, vtkIdType n, std::mt19937_64& rng, std::vector<double>* normals = nullptr)
{
  std::vector<double> tri;
  std::vector<double> area;
  std::vector<double> triNormal;
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  double total = 0.0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    if (size != 3)
    {
      continue;
    }
    double p[3][3];
    for (int v = 0; v < 3; ++v)
    {
      mesh->GetPoint(ids[v], p[v]);
      tri.insert(tri.end(), p[v], p[v] + 3);
    }
    double e1[3], e2[3], c[3];
    for (int a = 0; a < 3; ++a)
    {
      e1[a] = p[1][a] - p[0][a];
      e2[a] = p[2][a] - p[0][a];
    }
    c[0] = e1[1] * e2[2] - e1[2] * e2[1];
    c[1] = e1[2] * e2[0] - e1[0] * e2[2];
    c[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const double length = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    total += 0.5 * length;
    area.push_back(total);
    for (int a = 0; a < 3 && normals; ++a)
    {
      triNormal.push_back(length > 0 ? c[a] / length : 0.0);
    }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> out(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const size_t t =
      std::min<size_t>(std::upper_bound(area.begin(), area.end(), unit(rng) * total) - area.begin(),
        area.size() - 1);
    const double s = std::sqrt(unit(rng));
    const double r = unit(rng);
    const double b0 = 1.0 - s, b1 = s * (1.0 - r), b2 = s * r;
    for (int a = 0; a < 3; ++a)
    {
      out[3 * i + a] = b0 * tri[9 * t + a] + b1 * tri[9 * t + 3 + a] + b2 * tri[9 * t + 6 + a];
    }
    if (normals)
    {
      normals->insert(normals->end(), &triNormal[3 * t], &triNormal[3 * t] + 3);
    }
  }
  return out;
}

/// A noisy cloud with an "Outlier" point array: 0 for the true points, 1 for the
/// uniform outliers (relabelled 2 by Truth::FarOutliers when farther than 3 noise sd
/// from the surface).
/// With `clean` and `normals`: the samples before the noise and their triangles' normals.
vtkSmartPointer<vtkPolyData> NoisyCloud(vtkPolyData* mesh, vtkIdType n, bool outliers,
  std::uint64_t seed, std::vector<double>* clean = nullptr, std::vector<double>* normals = nullptr)
{
  std::mt19937_64 rng(seed);
  std::vector<double> xyz = Sample(mesh, n, rng, normals);
  if (clean)
  {
    *clean = xyz;
  }
  double b[6];
  mesh->GetBounds(b);
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  std::normal_distribution<double> noise(0.0, 0.005 * diagonal);
  for (double& x : xyz)
  {
    x += noise(rng);
  }
  vtkNew<vtkIntArray> flag;
  flag->SetName("Outlier");
  flag->SetNumberOfValues(n);
  flag->FillValue(0);
  if (outliers)
  {
    std::vector<vtkIdType> order(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      order[i] = i;
    }
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (vtkIdType j = 0; j < n / 100; ++j)
    {
      const vtkIdType i = order[j];
      flag->SetValue(i, 1);
      for (int a = 0; a < 3; ++a)
      {
        xyz[3 * i + a] = b[2 * a] + unit(rng) * (b[2 * a + 1] - b[2 * a]);
      }
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(flag);
  return cloud;
}

/// Distances to the true surface and the true-surface samples for coverage.
struct Truth
{
  vtkSmartPointer<vtkStaticCellLocator> Surface;
  std::vector<double> Dense;
  vtkSmartPointer<vtkPolyData> EdgeLines;      // the sharp edges, or none
  vtkSmartPointer<vtkStaticCellLocator> Edges; // on EdgeLines
  double Band = 0.0;                           // "near a crease": within this of an edge

  /// The surface, its dense samples, and its sharp edges: those whose faces' normals
  /// differ by more than 30 degrees; near them means within 1% of the diagonal.
  Truth(vtkPolyData* mesh, std::uint64_t seed)
  {
    this->Surface = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Surface->SetDataSet(mesh);
    this->Surface->BuildLocator();
    std::mt19937_64 denseRng(seed + 1000);
    this->Dense = Sample(mesh, 100000, denseRng);
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(mesh);
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputConnection(merge->GetOutputPort());
    edges->FeatureEdgesOn();
    edges->SetFeatureAngle(30.0);
    edges->BoundaryEdgesOff();
    edges->NonManifoldEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    this->Band = 0.01 * mesh->GetLength();
    if (edges->GetOutput()->GetNumberOfLines() > 0)
    {
      this->EdgeLines = edges->GetOutput();
      this->Edges = vtkSmartPointer<vtkStaticCellLocator>::New();
      this->Edges->SetDataSet(this->EdgeLines);
      this->Edges->BuildLocator();
    }
  }

  /// The RMS distance to the surface of the points within Band of a sharp edge; -1
  /// without sharp edges (or without such points).
  double CreaseRMS(vtkPoints* points) const
  {
    if (!this->Edges)
    {
      return -1.0;
    }
    vtkNew<vtkGenericCell> cell;
    double sum = 0.0;
    vtkIdType count = 0;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double x[3], closest[3], d2;
      vtkIdType cellId;
      int subId;
      points->GetPoint(i, x);
      this->Edges->FindClosestPoint(x, closest, cell, cellId, subId, d2);
      if (d2 <= this->Band * this->Band)
      {
        sum += this->Distance2(points, i, cell);
        ++count;
      }
    }
    return count > 0 ? std::sqrt(sum / count) : -1.0;
  }

  /// The squared distance from point i of `points` to the surface.
  double Distance2(vtkPoints* points, vtkIdType i, vtkGenericCell* cell) const
  {
    double x[3], closest[3], d2;
    vtkIdType cellId;
    int subId;
    points->GetPoint(i, x);
    this->Surface->FindClosestPoint(x, closest, cell, cellId, subId, d2);
    return d2;
  }

  double RMS(vtkPoints* points) const
  {
    vtkNew<vtkGenericCell> cell;
    double sum = 0.0;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      sum += this->Distance2(points, i, cell);
    }
    return std::sqrt(sum / std::max<vtkIdType>(points->GetNumberOfPoints(), 1));
  }

  /// The outliers (label >= 1) of `cloud` farther than `distance` from the surface;
  /// with `relabel`, they are labelled 2.
  vtkIdType FarOutliers(vtkPolyData* cloud, double distance, bool relabel) const
  {
    auto* flag = vtkIntArray::SafeDownCast(cloud->GetPointData()->GetArray("Outlier"));
    vtkNew<vtkGenericCell> cell;
    vtkIdType far = 0;
    for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
    {
      if (flag->GetValue(i) > 0 &&
        this->Distance2(cloud->GetPoints(), i, cell) > distance * distance)
      {
        ++far;
        if (relabel)
        {
          flag->SetValue(i, 2);
        }
      }
    }
    return far;
  }

  double Coverage(vtkPolyData* cloud) const
  {
    vtkNew<vtkKdTreePointLocator> locator;
    locator->SetDataSet(cloud);
    locator->BuildLocator();
    const size_t m = this->Dense.size() / 3;
    double sum = 0.0;
    for (size_t i = 0; i < m; ++i)
    {
      const double* x = &this->Dense[3 * i];
      double y[3];
      cloud->GetPoint(locator->FindClosestPoint(x), y);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
    return sum / static_cast<double>(m);
  }
};

struct Row
{
  std::string Surface, Cloud, Mapping, Outliers;
  int Iterations = 0;
  double RMS = 0, Creases = 0, Coverage = 0, Seconds = 0;
  vtkIdType Removed = 0, OutliersRemoved = 0, TrueRemoved = 0, OutlierCount = 0, TrueCount = 0;
  vtkIdType FarRemoved = 0, FarCount = 0, FarLeft = 0;
};

/// The points whose "Outlier" label is at least `label`.
vtkIdType CountLabelled(vtkPolyData* cloud, int label)
{
  auto* flag = vtkIntArray::SafeDownCast(cloud->GetPointData()->GetArray("Outlier"));
  vtkIdType count = 0;
  for (vtkIdType i = 0; flag && i < flag->GetNumberOfValues(); ++i)
  {
    count += flag->GetValue(i) >= label ? 1 : 0;
  }
  return count;
}

/// A ratio with three decimals, "-" when undefined (negative).
std::string Ratio(double value)
{
  if (value < 0)
  {
    return "-";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", value);
  return text;
}

std::string Percent(vtkIdType part, vtkIdType whole)
{
  if (whole == 0)
  {
    return "-";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f%%", 100.0 * part / whole);
  return text;
}

/// The median of `repeats` runs of `filter`, in seconds.
double MedianSeconds(vtkAlgorithm* filter, int repeats)
{
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r)
  {
    filter->Modified();
    const auto start = Clock::now();
    filter->Update();
    seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

/// The median time of each of `count` filters over `repeats` runs, the runs interleaved
/// so that a change of the machine's load hits all alike.
void InterleavedMedians(
  const vtkSmartPointer<vtkRBFKNNSmoothFilter>* runs, int count, int repeats, double* median)
{
  std::vector<std::vector<double>> times(count);
  for (int r = 0; r < repeats; ++r)
  {
    for (int c = 0; c < count; ++c)
    {
      times[c].push_back(MedianSeconds(runs[c], 1));
    }
  }
  for (int c = 0; c < count; ++c)
  {
    std::sort(times[c].begin(), times[c].end());
    median[c] = times[c][times[c].size() / 2];
  }
}

/// The true normals of a surface's noisy cloud: the sampled triangles' normals, signed
/// outward (by the closest cell of the mesh with vtkPolyDataNormals' auto-oriented cell
/// normals) when the mesh is closed.
struct NormalTruth
{
  std::vector<double> Normals; // unit, one per cloud point
  bool Closed = false;

  NormalTruth(vtkPolyData* mesh, const std::vector<double>& clean, std::vector<double> normals)
    : Normals(std::move(normals))
  {
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(mesh);
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputConnection(merge->GetOutputPort());
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    this->Closed = edges->GetOutput()->GetNumberOfLines() == 0;
    if (!this->Closed)
    {
      return;
    }
    vtkNew<vtkPolyDataNormals> oriented;
    oriented->SetInputConnection(merge->GetOutputPort());
    oriented->SplittingOff();
    oriented->ConsistencyOn();
    oriented->AutoOrientNormalsOn();
    oriented->ComputeCellNormalsOn();
    oriented->ComputePointNormalsOff();
    oriented->Update();
    vtkPolyData* surface = oriented->GetOutput();
    vtkDataArray* cellNormals = surface->GetCellData()->GetNormals();
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(surface);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> cell;
    for (size_t i = 0; i < clean.size() / 3; ++i)
    {
      double closest[3], d2, outward[3];
      vtkIdType cellId;
      int subId;
      locator->FindClosestPoint(&clean[3 * i], closest, cell, cellId, subId, d2);
      cellNormals->GetTuple(cellId, outward);
      if (vtkMath::Dot(outward, &this->Normals[3 * i]) < 0)
      {
        for (int a = 0; a < 3; ++a)
        {
          this->Normals[3 * i + a] = -this->Normals[3 * i + a];
        }
      }
    }
  }
};

/// Angle errors and orientation of an output's normals against the truth.
struct NormalScore
{
  double Mean = 0, P95 = 0, Outward = 0, Facing = 0;

  NormalScore(vtkPolyData* out, const NormalTruth& truth, const double viewpoint[3])
  {
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    vtkDataArray* index = out->GetPointData()->GetArray("TrueIndex");
    const vtkIdType m = out->GetNumberOfPoints();
    std::vector<double> errors(m);
    vtkIdType outward = 0, facing = 0;
    for (vtkIdType i = 0; i < m; ++i)
    {
      double n[3], p[3];
      normals->GetTuple(i, n);
      out->GetPoint(i, p);
      const double* t = &truth.Normals[3 * static_cast<vtkIdType>(index->GetTuple1(i))];
      const double dot = vtkMath::Dot(n, t) / vtkMath::Norm(n);
      errors[i] = vtkMath::DegreesFromRadians(std::acos(std::min(1.0, std::abs(dot))));
      outward += dot > 0 ? 1 : 0;
      const double toViewpoint[3] = { viewpoint[0] - p[0], viewpoint[1] - p[1],
        viewpoint[2] - p[2] };
      facing += vtkMath::Dot(n, toViewpoint) >= 0 ? 1 : 0;
    }
    for (double e : errors)
    {
      this->Mean += e / std::max<vtkIdType>(m, 1);
    }
    std::sort(errors.begin(), errors.end());
    this->P95 = m > 0 ? errors[static_cast<size_t>(0.95 * (m - 1))] : 0.0;
    this->Outward = static_cast<double>(outward) / std::max<vtkIdType>(m, 1);
    this->Facing = static_cast<double>(facing) / std::max<vtkIdType>(m, 1);
  }
};

/// The normals table: vtkPCANormalEstimation (same k, graph-traversal orientation) on
/// the noisy input against ComputeNormals (estimator, and TangentPlane 4 iterations in
/// each orientation mode), with the cost relative to the same smoothing without
/// normals; then the normals targets. False when a target is missed.
bool NormalsTable(const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& surfaces,
  vtkIdType n, int repeats, std::uint64_t seed)
{
  std::printf("\nNormals: angle to the sampled triangle's normal (unoriented, degrees; mean and "
              "95th percentile), share agreeing with the outward normal (closed meshes), share "
              "facing the viewpoint, time (median of %d) and its cost relative to the same "
              "smoothing without ComputeNormals; k = 25, noise cloud.\n\n",
    repeats);
  std::printf("| surface | closed | method | mean error | p95 error | outward | facing viewpoint "
              "| time | cost |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  bool errorOk = true, outwardOk = true, facingOk = true, costOk = true;
  double worstError = 0, worstOutward = 1, worstFacing = 1, worstCost = 0;
  for (const auto& surface : surfaces)
  {
    std::vector<double> clean, normals;
    auto noisy = NoisyCloud(surface.second, n, false, seed, &clean, &normals);
    const NormalTruth truth(surface.second, clean, std::move(normals));
    vtkNew<vtkPolyData> cloud;
    cloud->ShallowCopy(noisy);
    vtkNew<vtkIdTypeArray> index;
    index->SetName("TrueIndex");
    index->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      index->SetValue(i, i);
    }
    cloud->GetPointData()->AddArray(index);
    double bounds[6];
    cloud->GetBounds(bounds);
    const double diagonal = cloud->GetLength();
    const double viewpoint[3] = { bounds[1] + diagonal, bounds[3] + 0.5 * diagonal,
      0.5 * (bounds[4] + bounds[5]) };
    auto row = [&](const char* method, vtkPolyData* out, double seconds, double cost)
    {
      const NormalScore score(out, truth, viewpoint);
      char costText[32] = "-";
      if (cost > 0)
      {
        std::snprintf(costText, sizeof(costText), "%.2fx", cost);
      }
      std::printf("| %s | %s | %s | %.2f | %.2f | %s | %.2f%% | %.0f ms | %s |\n",
        surface.first.c_str(), truth.Closed ? "yes" : "no", method, score.Mean, score.P95,
        truth.Closed
          ? Percent(static_cast<vtkIdType>(std::llround(score.Outward * 1e6)), 1000000).c_str()
          : "-",
        100 * score.Facing, 1e3 * seconds, costText);
      std::fflush(stdout);
      return score;
    };

    vtkNew<vtkPCANormalEstimation> pca;
    pca->SetInputData(cloud);
    pca->SetSampleSize(25);
    pca->SetNormalOrientationToGraphTraversal();
    const double pcaSeconds = MedianSeconds(pca, repeats);
    const NormalScore reference =
      row("vtkPCANormalEstimation (graph traversal)", pca->GetOutput(), pcaSeconds, 0);

    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // the table's row as it was measured
    filter->SetInputData(cloud);
    filter->SetNumberOfIterations(0);
    filter->ComputeNormalsOn();
    row("RBFKNN estimator (0 iterations, None)", filter->GetOutput(),
      MedianSeconds(filter, repeats), 0);

    // The smoothing without normals (0) and with each orientation mode (1 + mode), the
    // repeats interleaved so that a change of the machine's load hits all alike.
    vtkSmartPointer<vtkRBFKNNSmoothFilter> runs[4];
    for (int c = 0; c < 4; ++c)
    {
      runs[c] = vtkSmartPointer<vtkRBFKNNSmoothFilter>::New();
      runs[c]->SetInputData(cloud);
      runs[c]->SetMappingModeToTangentPlane();
      runs[c]->SetNumberOfIterations(4);
      runs[c]->SetComputeNormals(c > 0);
      runs[c]->SetNormalOrientationMode(std::max(c - 1, 0));
      runs[c]->SetViewpoint(viewpoint[0], viewpoint[1], viewpoint[2]);
    }
    double median[4];
    InterleavedMedians(runs, 4, repeats, median);
    const double base = median[0];
    for (int mode : { vtkRBFKNNSmoothFilter::NONE, vtkRBFKNNSmoothFilter::VIEWPOINT,
           vtkRBFKNNSmoothFilter::CONSISTENT })
    {
      vtkRBFKNNSmoothFilter* filter = runs[mode + 1];
      const double seconds = median[mode + 1];
      const std::string method =
        std::string("TangentPlane, 4 it., ") + filter->GetNormalOrientationModeAsString();
      const NormalScore score = row(method.c_str(), filter->GetOutput(), seconds, seconds / base);
      worstCost = std::max(worstCost, seconds / base);
      costOk = costOk && seconds <= 1.3 * base;
      if (mode == vtkRBFKNNSmoothFilter::NONE)
      {
        worstError = std::max(worstError, score.Mean / reference.Mean);
        errorOk = errorOk && score.Mean <= 0.8 * reference.Mean;
      }
      else if (mode == vtkRBFKNNSmoothFilter::VIEWPOINT)
      {
        worstFacing = std::min(worstFacing, score.Facing);
        facingOk = facingOk && score.Facing == 1.0;
      }
      else if (truth.Closed)
      {
        worstOutward = std::min(worstOutward, score.Outward);
        outwardOk = outwardOk && score.Outward >= 0.99;
      }
    }
    std::printf("| %s | %s | TangentPlane, 4 it., no normals | - | - | - | - | %.0f ms | 1.00x |\n",
      surface.first.c_str(), truth.Closed ? "yes" : "no", 1e3 * base);
  }
  auto verdict = [](bool ok) { return ok ? "holds" : "MISSED"; };
  std::printf("\nNormals targets, on every surface (worst case in brackets):\n");
  std::printf(
    "- TangentPlane 4 it. mean angle error <= 0.8x vtkPCANormalEstimation's: %s (%.2fx)\n",
    verdict(errorOk), worstError);
  std::printf("- CONSISTENT outward on >= 99%% of the points of closed meshes: %s (%.2f%%)\n",
    verdict(outwardOk), 100 * worstOutward);
  std::printf("- VIEWPOINT facing the viewpoint on 100%% of the points: %s (%.4f%%)\n",
    verdict(facingOk), 100 * worstFacing);
  std::printf("- cost of ComputeNormals (each orientation) <= 1.3x the smoothing without: %s "
              "(%.2fx)\n",
    verdict(costOk), worstCost);
  return errorOk && outwardOk && facingOk && costOk;
}

/// The FeaturePreserving table: the noise cloud of each surface, TangentPlane with and
/// without FeaturePreserving, 1 and 4 iterations; the RMS near the sharp edges and
/// everywhere in % of the diagonal, the coverage relative to the input's, the time
/// (median of the repeats, the four runs interleaved); then the targets at 4 iterations.
/// False when a target is missed.
bool FeatureTable(const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& surfaces,
  vtkIdType n, int repeats, std::uint64_t seed)
{
  std::printf("\nFeaturePreserving: RMS distance to the true surface of the output points within "
              "1%% of the diagonal of a sharp edge (faces' normals more than 30 degrees apart) "
              "and of all of them, in %% of the diagonal; coverage relative to the noisy "
              "input's; time (median of %d); noise cloud, TangentPlane, NeighborCount.\n\n",
    repeats);
  std::printf("| surface | method | it. | near creases | everywhere | coverage | time |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  bool creaseOk = true, rmsOk = true, coverageOk = true, timeOk = true;
  double worstCrease = 0, worstRms = 0, worstCoverage = 0, worstTime = 0;
  for (const auto& surface : surfaces)
  {
    const Truth truth(surface.second, seed);
    auto cloud = NoisyCloud(surface.second, n, false, seed);
    const double percent = 100.0 / surface.second->GetLength();
    const double coverage0 = truth.Coverage(cloud);
    auto crease = [&](vtkPoints* points)
    {
      const double rms = truth.CreaseRMS(points);
      return rms < 0 ? std::string("-") : Ratio(percent * rms) + "%";
    };
    std::printf("| %s | noisy input | - | %s | %.3f%% | 1.000 | - |\n", surface.first.c_str(),
      crease(cloud->GetPoints()).c_str(), percent * truth.RMS(cloud->GetPoints()));
    // 0: 1 it., 1: 1 it. + FP, 2: 4 it., 3: 4 it. + FP, 4: the defaults (automatic).
    vtkSmartPointer<vtkRBFKNNSmoothFilter> runs[5];
    for (int c = 0; c < 5; ++c)
    {
      runs[c] = vtkSmartPointer<vtkRBFKNNSmoothFilter>::New();
      runs[c]->SetInputData(cloud);
      if (c < 4)
      {
        runs[c]->SetMappingModeToTangentPlane();
        runs[c]->SetNumberOfIterations(c < 2 ? 1 : 4);
        runs[c]->SetFeaturePreserving(c % 2 == 1);
      }
    }
    double creases[5], rms[5], coverage[5], seconds[5];
    InterleavedMedians(runs, 5, repeats, seconds);
    for (int c = 0; c < 5; ++c)
    {
      vtkPolyData* out = runs[c]->GetOutput();
      creases[c] = truth.CreaseRMS(out->GetPoints());
      rms[c] = truth.RMS(out->GetPoints());
      coverage[c] = truth.Coverage(out) / coverage0;
      char passes[32];
      std::snprintf(passes, sizeof(passes), "%.2f", runs[c]->GetIterationsDone());
      std::printf("| %s | %s | %s | %s | %.3f%% | %.3f | %.0f ms |\n", surface.first.c_str(),
        c == 4 ? "defaults (automatic iterations)"
               : (c % 2 ? "TangentPlane + FeaturePreserving" : "TangentPlane"),
        passes, crease(out->GetPoints()).c_str(), percent * rms[c], coverage[c], 1e3 * seconds[c]);
      std::fflush(stdout);
    }
    if (creases[2] > 0)
    {
      worstCrease = std::max(worstCrease, creases[3] / creases[2]);
      creaseOk = creaseOk && creases[3] <= 0.6 * creases[2];
    }
    worstRms = std::max(worstRms, rms[3] / rms[2]);
    rmsOk = rmsOk && rms[3] <= 1.05 * rms[2];
    worstCoverage = std::max(worstCoverage, coverage[3] / coverage[2]);
    coverageOk = coverageOk && coverage[3] <= coverage[2];
    worstTime = std::max(worstTime, seconds[3] / seconds[2]);
    timeOk = timeOk && seconds[3] <= 1.5 * seconds[2];
  }
  auto verdict = [](bool ok) { return ok ? "holds" : "MISSED"; };
  std::printf("\nFeaturePreserving targets, 4 iterations, against TangentPlane alone, on every "
              "surface (worst case in brackets):\n");
  std::printf("- near creases <= 0.6x (surfaces with sharp edges): %s (%.3fx)\n", verdict(creaseOk),
    worstCrease);
  std::printf("- everywhere <= 1.05x: %s (%.3fx); coverage no worse: %s (%.3fx)\n", verdict(rmsOk),
    worstRms, verdict(coverageOk), worstCoverage);
  std::printf("- time <= 1.5x: %s (%.2fx)\n", verdict(timeOk), worstTime);
  return creaseOk && rmsOk && coverageOk && timeOk;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkIdType n = 40000;
  int repeats = 3;
  std::uint64_t seed = 1;
  std::vector<std::string> meshes;
  bool normalsOnly = false, featuresOnly = false;
  std::string only; // --surface: that surface alone
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--normals-only")
    {
      normalsOnly = true;
    }
    else if (arg == "--features-only")
    {
      featuresOnly = true;
    }
    else if (arg == "--surface" && a + 1 < argc)
    {
      only = argv[++a];
    }
    else if (arg == "--points" && a + 1 < argc)
    {
      n = std::atoll(argv[++a]);
    }
    else if (arg == "--repeats" && a + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++a]));
    }
    else if (arg == "--seed" && a + 1 < argc)
    {
      seed = std::strtoull(argv[++a], nullptr, 10);
    }
    else if (arg == "--help" || arg == "-h")
    {
      std::printf(
        "usage: %s [--points N] [--repeats R] [--seed S] [--normals-only] [--features-only] "
        "[--surface NAME] [mesh.ply ...]\n",
        argv[0]);
      return EXIT_SUCCESS;
    }
    else
    {
      meshes.push_back(arg);
    }
  }

  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> surfaces = {
    { "Bracket", Bracket() }, { "Block", Block() }, { "Cylinder", Cylinder() }, { "Bumps", Bumps() }
  };
  for (const auto& path : meshes)
  {
    auto mesh = ReadMesh(path);
    if (!mesh)
    {
      std::printf("skipped %s: missing, unreadable or without faces\n", path.c_str());
      continue;
    }
    surfaces.emplace_back(path.substr(path.find_last_of('/') + 1), mesh);
  }

  if (!only.empty())
  {
    surfaces.erase(std::remove_if(surfaces.begin(), surfaces.end(),
                     [&](const std::pair<std::string, vtkSmartPointer<vtkPolyData>>& s)
                     { return s.first != only; }),
      surfaces.end());
  }
  if (featuresOnly)
  {
    std::printf("RBFKNN quality benchmark, VTK %s: %lld points per cloud, noise sd = 0.5%% of "
                "the bounding-box diagonal.\n",
      vtkVersion::GetVTKVersion(), static_cast<long long>(n));
    FeatureTable(surfaces, n, repeats, seed);
    return EXIT_SUCCESS;
  }
  if (normalsOnly)
  {
    std::printf("RBFKNN quality benchmark, VTK %s: %lld points per cloud, noise sd = 0.5%% of "
                "the bounding-box diagonal.\n",
      vtkVersion::GetVTKVersion(), static_cast<long long>(n));
    NormalsTable(surfaces, n, repeats, seed);
    return EXIT_SUCCESS;
  }
  std::printf("RBFKNN quality benchmark, VTK %s: %lld points per cloud, noise sd = 0.5%% of the "
              "bounding-box diagonal, outliers 1%% uniform in the bounding box; default "
              "parameters (k = 25); ratios relative to the noisy input; time: median of %d.\n\n",
    vtkVersion::GetVTKVersion(), static_cast<long long>(n), repeats);
  std::printf("| surface | cloud | mapping | outliers | it. | RMS | near creases | coverage | "
              "removed | outliers removed | of those > 3 sd off | still > 3 sd off | true points "
              "removed | time |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");

  std::vector<Row> rows;
  for (const auto& surface : surfaces)
  {
    const Truth truth(surface.second, seed);
    for (bool outliers : { false, true })
    {
      auto cloud = NoisyCloud(surface.second, n, outliers, seed);
      const double rms0 = truth.RMS(cloud->GetPoints());
      const double creases0 = truth.CreaseRMS(cloud->GetPoints());
      const double coverage0 = truth.Coverage(cloud);
      const double diagonal = surface.second->GetLength();
      const vtkIdType farCount = truth.FarOutliers(cloud, 3 * 0.005 * diagonal, true);
      const vtkIdType outlierCount = CountLabelled(cloud, 1);
      for (int mapping : { vtkRBFKNNSmoothFilter::DISTANCE, vtkRBFKNNSmoothFilter::TANGENT_PLANE })
      {
        for (int outlierMode :
          { vtkRBFKNNSmoothFilter::NEIGHBOR_COUNT, vtkRBFKNNSmoothFilter::STATISTICAL })
        {
          for (int iterations : { 1, 4 })
          {
            vtkNew<vtkRBFKNNSmoothFilter> filter;
            filter->SetInputData(cloud);
            filter->SetMappingMode(mapping);
            filter->SetOutlierMode(outlierMode);
            filter->SetNumberOfIterations(iterations);
            const double seconds = MedianSeconds(filter, repeats);
            vtkPolyData* out = filter->GetOutput();
            Row row;
            row.Surface = surface.first;
            row.Cloud = outliers ? "noise+outliers" : "noise";
            row.Mapping = filter->GetMappingModeAsString();
            row.Outliers = filter->GetOutlierModeAsString();
            row.Iterations = iterations;
            row.RMS = truth.RMS(out->GetPoints()) / rms0;
            row.Creases = creases0 > 0 ? truth.CreaseRMS(out->GetPoints()) / creases0 : -1.0;
            row.Coverage = truth.Coverage(out) / coverage0;
            row.Seconds = seconds;
            row.Removed = n - out->GetNumberOfPoints();
            row.OutlierCount = outlierCount;
            row.TrueCount = n - outlierCount;
            row.OutliersRemoved = outlierCount - CountLabelled(out, 1);
            row.FarCount = farCount;
            row.FarRemoved = farCount - CountLabelled(out, 2);
            row.TrueRemoved = row.Removed - row.OutliersRemoved;
            row.FarLeft = truth.FarOutliers(out, 3 * 0.005 * diagonal, false);
            std::printf("| %s | %s | %s | %s | %d | %.3f | %s | %.3f | %lld | %s | %s | %s | %s | "
                        "%.0f ms |\n",
              row.Surface.c_str(), row.Cloud.c_str(), row.Mapping.c_str(), row.Outliers.c_str(),
              iterations, row.RMS, Ratio(row.Creases).c_str(), row.Coverage,
              static_cast<long long>(row.Removed),
              Percent(row.OutliersRemoved, outlierCount).c_str(),
              Percent(row.FarRemoved, farCount).c_str(), Percent(row.FarLeft, farCount).c_str(),
              Percent(row.TrueRemoved, row.TrueCount).c_str(), 1e3 * row.Seconds);
            std::fflush(stdout);
            rows.push_back(row);
          }
        }
      }
    }
  }

  // The targets of the tangent-plane mode (4 iterations), on every surface.
  auto find = [&](const Row& like, const char* mapping, const char* outliers) -> const Row*
  {
    for (const Row& r : rows)
    {
      if (r.Surface == like.Surface && r.Cloud == like.Cloud && r.Iterations == like.Iterations &&
        r.Mapping == mapping && r.Outliers == outliers)
      {
        return &r;
      }
    }
    return nullptr;
  };
  bool rmsOk = true, coverageOk = true, outlierRmsOk = true, caughtOk = true, farOk = true,
       spareOk = true, timeOk = true;
  double worstRms = 0, worstCoverage = 0, worstOutlierRms = 0, worstCaught = 1, worstFar = 1,
         worstSpared = 0, worstTime = 0, nearShare = 0;
  for (const Row& r : rows)
  {
    if (r.Iterations != 4 || r.Mapping != "TangentPlane")
    {
      continue;
    }
    if (r.Cloud == "noise" && r.Outliers == "NeighborCount")
    {
      worstRms = std::max(worstRms, r.RMS);
      worstCoverage = std::max(worstCoverage, r.Coverage);
      rmsOk = rmsOk && r.RMS <= 0.35;
      coverageOk = coverageOk && r.Coverage <= 0.80;
      if (const Row* d = find(r, "Distance", "NeighborCount"))
      {
        worstTime = std::max(worstTime, r.Seconds / d->Seconds);
        timeOk = timeOk && r.Seconds <= 1.5 * d->Seconds;
      }
    }
    if (r.Cloud == "noise+outliers" && r.Outliers == "Statistical")
    {
      const double caught = static_cast<double>(r.OutliersRemoved) / r.OutlierCount;
      const double far = static_cast<double>(r.FarRemoved) / r.FarCount;
      const double spared = static_cast<double>(r.TrueRemoved) / r.TrueCount;
      worstFar = std::min(worstFar, far);
      farOk = farOk && far >= 0.95;
      nearShare = std::max(nearShare, 1.0 - static_cast<double>(r.FarCount) / r.OutlierCount);
      worstOutlierRms = std::max(worstOutlierRms, r.RMS);
      worstCaught = std::min(worstCaught, caught);
      worstSpared = std::max(worstSpared, spared);
      outlierRmsOk = outlierRmsOk && r.RMS <= 0.25;
      caughtOk = caughtOk && caught >= 0.95;
      spareOk = spareOk && spared <= 0.01;
    }
  }
  auto verdict = [](bool ok) { return ok ? "holds" : "MISSED"; };
  std::printf(
    "\nTargets, TangentPlane, 4 iterations, on every surface (worst case in brackets):\n");
  std::printf("- noise: RMS <= 0.35x: %s (%.3f); coverage <= 0.80x: %s (%.3f)\n", verdict(rmsOk),
    worstRms, verdict(coverageOk), worstCoverage);
  std::printf("- noise+outliers, Statistical: RMS <= 0.25x: %s (%.3f); >= 95%% of the outliers "
              "removed: %s (%.1f%%); <= 1%% of the true points removed: %s (%.2f%%)\n",
    verdict(outlierRmsOk), worstOutlierRms, verdict(caughtOk), 100 * worstCaught, verdict(spareOk),
    100 * worstSpared);
  std::printf("  (up to %.1f%% of the outliers fall within 3 noise sd of the surface, where no "
              "test can tell them from true points; of the others, >= 95%% removed: %s "
              "(%.1f%%))\n",
    100 * nearShare, verdict(farOk), 100 * worstFar);
  std::printf("- time <= 1.5x Distance (noise, NeighborCount, 4 iterations): %s (%.2fx)\n",
    verdict(timeOk), worstTime);
  NormalsTable(surfaces, n, repeats, seed);
  FeatureTable(surfaces, n, repeats, seed);
  return EXIT_SUCCESS;
}
