// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The search structure's fast paths against their literal forms, on 1, 2 and 4
// threads: SpatialOrder (a threaded radix sort of the Morton codes, then each run of
// one code by position) equals a comparison sort by (code, coordinates, index), on a
// cloud with exact duplicates and with distinct points that share a Morton cell; and
// NNSearch on a cloud split into one locator piece a thread equals NNSearch on one
// locator, for queries inside, at the edge of and outside the cloud's box.
#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSysSpatialOrder.h"

#include "rbfknnTestHelpers.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace
{
using rbfknn::detail::Coordinates;

/// 300,000 points (two sort chunks from 2 threads on): lattice sites with 2 to 12
/// points each, half of them exact copies and half a hair apart (far below a Morton
/// cell), in random order.
Coordinates TiedCloud()
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-9, 1e-9);
  std::uniform_int_distribution<int> copies(2, 12);
  Coordinates xyz;
  for (int site = 0; xyz.size() < 3 * 300000; ++site)
  {
    const double x[3] = { (site % 40) * 0.025, (site / 40 % 40) * 0.025,
      (site / 1600 % 40) * 0.025 };
    const int count = copies(rng);
    for (int c = 0; c < count; ++c)
    {
      for (int a = 0; a < 3; ++a)
      {
        xyz.push_back(x[a] + (c % 2 ? jitter(rng) : 0.0));
      }
    }
  }
  xyz.resize(3 * 300000);
  // Shuffle the points, not the coordinates.
  std::vector<vtkIdType> perm(xyz.size() / 3);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Coordinates shuffled(xyz.size());
  for (size_t i = 0; i < perm.size(); ++i)
  {
    std::copy_n(&xyz[3 * perm[i]], 3, &shuffled[3 * i]);
  }
  return shuffled;
}

/// The literal order: indices sorted by (code, x, y, z, index).
std::vector<vtkIdType> ReferenceOrder(const Coordinates& xyz, const rbfknn::detail::MortonGrid& f)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  std::vector<std::uint64_t> codes(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    codes[i] = f.Code(&xyz[3 * i]);
  }
  std::vector<vtkIdType> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b)
    {
      if (codes[a] != codes[b])
      {
        return codes[a] < codes[b];
      }
      for (int c = 0; c < 3; ++c)
      {
        if (xyz[3 * a + c] != xyz[3 * b + c])
        {
          return xyz[3 * a + c] < xyz[3 * b + c];
        }
      }
      return a < b;
    });
  return order;
}

/// The neighbourhoods (ids and squared distances) of `queries` through `cloud`.
std::vector<double> Neighborhoods(
  const rbfknn::detail::SearchCloud& cloud, const Coordinates& queries, double radius, int k)
{
  const rbfknn::detail::NeighborSearch search(
    cloud.Pieces, cloud.LocationXYZ(), cloud.LocationStart(), cloud.Sorted.Order.data(), radius, k);
  rbfknn::detail::NeighborScratch scratch;
  std::vector<double> out;
  for (size_t q = 0; q < queries.size() / 3; ++q)
  {
    search.Find(&queries[3 * q], scratch);
    out.push_back(static_cast<double>(scratch.Neighbors.size()));
    for (const auto& neighbor : scratch.Neighbors)
    {
      out.push_back(static_cast<double>(neighbor.Id));
      out.push_back(neighbor.Dist2);
    }
  }
  return out;
}
} // namespace

int TestRBFKNNSearchPieces(int, char*[])
{
  RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
  const Coordinates tied = TiedCloud();
  rbfknn::detail::MortonGrid frame;
  rbfknn::detail::SpatialOrder(tied, &frame);
  const std::vector<vtkIdType> reference = ReferenceOrder(tied, frame);

  // Surface-like points for the search, and queries among them, on the box's faces and
  // beyond it (their codes clamp).
  auto sphere = rbfknn_test::NoisySphere(70000, 1.0, 0.02, 5);
  Coordinates xyz;
  for (const auto& p : sphere)
  {
    xyz.insert(xyz.end(), { p[0], p[1], p[2] });
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> where(-1.6, 1.6);
  Coordinates queries;
  for (int q = 0; q < 3000; ++q)
  {
    queries.insert(queries.end(), { where(rng), where(rng), where(rng) });
  }
  for (int q = 0; q < 2000; ++q)
  {
    queries.insert(queries.end(), xyz.begin() + 3 * 31 * q, xyz.begin() + 3 * 31 * q + 3);
  }
  queries.insert(queries.end(), { 1.02, 0.0, 0.0, -1.02, 0.0, 0.0, 0.0, 0.0, 5.0 });

  std::vector<double> single;
  for (int threads : { 1, 2, 4 })
  {
    vtkSMPTools::Initialize(threads);
    const auto order = rbfknn::detail::SpatialOrder(tied);
    const bool same = std::equal(order.begin(), order.end(), reference.begin(), reference.end());
    std::printf("%d thread(s): SpatialOrder of %zu tied points %s the comparison sort\n", threads,
      reference.size(), same ? "equals" : "DIFFERS FROM");
    RBFKNN_CHECK(same);

    const rbfknn::detail::SearchCloud cloud = rbfknn::detail::MakeSearchCloud(xyz, nullptr);
    const size_t pieces = cloud.Pieces.Locators.size();
    // One a thread (STDThread may run fewer threads than asked: no more than the cores).
    const int running = vtkSMPTools::GetEstimatedNumberOfThreads();
    std::printf("%d thread(s) asked, %d running: %zu locator piece(s)\n", threads, running, pieces);
    RBFKNN_CHECK(pieces == static_cast<size_t>(std::min(running, 4)));
    const std::vector<double> found = Neighborhoods(cloud, queries, 0.3, 25);
    if (threads == 1)
    {
      single = found;
    }
    RBFKNN_CHECK(found == single);
  }
  vtkSMPTools::Initialize(0);
  return EXIT_SUCCESS;
}
