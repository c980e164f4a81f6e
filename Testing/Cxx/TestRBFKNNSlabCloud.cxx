// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The streamed search structure (SlabCloud) against the whole-cloud one, on 1, 2 and
// 4 threads: its order is a permutation with every slab in Morton order; two points
// with a slab between them are farther apart than the radius; walking the slabs as a
// streamed pass does (slab s read with s - 1 .. s + 1 loaded, then s - 1 unloaded),
// FindGroup over each slab's slots gives every point the same neighbourhood (ids and
// squared distances) as Find on a SearchCloud of the whole cloud; the unloaded slabs'
// pages are no longer resident. On a sphere, a long thin strip (many slabs), a dense
// cluster in a sparse cloud (uneven slabs), a cloud too small to cut and an empty one;
// then with exact duplicates (each distinct position one location of the locators): a
// copy of every 37th point of the sphere; 20,000 copies of one of its points, a run
// across the cut between two pieces; 20,000 copies of a point far from the sphere, a
// slab of one location (its second piece then holds no slot).
#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSmoothSlabCloud.h"
#include "rbfknnSysSpatialOrder.h"

#include "rbfknnTestHelpers.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace
{
using rbfknn::detail::Coordinates;
using rbfknn::detail::SlabCloud;

Coordinates Flatten(const std::vector<rbfknn_test::Point>& points)
{
  Coordinates xyz;
  for (const auto& p : points)
  {
    xyz.insert(xyz.end(), { p[0], p[1], p[2] });
  }
  return xyz;
}

/// A strip 20 long, 1 wide, a little noise across: about 20 / radius slabs.
Coordinates Strip(int n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> along(0.0, 20.0), across(0.0, 1.0), noise(-0.01, 0.01);
  Coordinates xyz;
  for (int i = 0; i < n; ++i)
  {
    xyz.insert(xyz.end(), { along(rng), across(rng), noise(rng) });
  }
  return xyz;
}

/// Nine tenths of the points in a tiny cluster, the rest spread over a box 40 times wider.
Coordinates Clustered(int n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wide(-2.0, 2.0), tight(0.0, 0.05);
  Coordinates xyz;
  for (int i = 0; i < n; ++i)
  {
    const bool inCluster = i % 10 != 0;
    for (int a = 0; a < 3; ++a)
    {
      xyz.push_back(inCluster ? tight(rng) : wide(rng));
    }
  }
  return xyz;
}

/// NNSearch of every point through a whole-cloud SearchCloud: (count, id, d2 ...) by point.
std::vector<std::vector<double>> Reference(const Coordinates& xyz, double radius, int k)
{
  const rbfknn::detail::SearchCloud cloud = rbfknn::detail::MakeSearchCloud(xyz, nullptr);
  const rbfknn::detail::NeighborSearch search(
    cloud.Pieces, cloud.LocationXYZ(), cloud.LocationStart(), cloud.Sorted.Order.data(), radius, k);
  rbfknn::detail::NeighborScratch scratch;
  std::vector<std::vector<double>> out(xyz.size() / 3);
  for (size_t i = 0; i < out.size(); ++i)
  {
    search.Find(&xyz[3 * i], scratch);
    for (const auto& neighbor : scratch.Neighbors)
    {
      out[i].push_back(static_cast<double>(neighbor.Id));
      out[i].push_back(neighbor.Dist2);
    }
  }
  return out;
}

/// The resident pages wholly inside [p, p + bytes) (Linux; elsewhere 0).
size_t ResidentPages(const void* p, size_t bytes)
{
#if defined(__linux__)
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (start + page - 1) / page * page;
  const std::uintptr_t last = (start + bytes) / page * page;
  if (last <= first)
  {
    return 0;
  }
  std::vector<unsigned char> flags((last - first) / page);
  if (mincore(reinterpret_cast<void*>(first), last - first, flags.data()) != 0)
  {
    return 0;
  }
  size_t resident = 0;
  for (unsigned char f : flags)
  {
    resident += f & 1;
  }
  return resident;
#else
  (void)p;
  (void)bytes;
  return 0;
#endif
}

/**
 * Walk `slabs` as a streamed pass does and compare every point's neighbourhood with
 * `reference`; check the slabs' order and separation. Returns the number of failures
 * (printed).
 */
int Walk(const char* name, const Coordinates& xyz, SlabCloud& slabs,
  const std::vector<std::vector<double>>& reference, double radius, size_t minimumSlabs)
{
  int failures = 0;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  const vtkIdType count = slabs.NumberOfSlabs();
  const vtkIdType* order = slabs.SlotOrder();
  // A permutation, slab by slab, each slab in Morton order.
  std::vector<vtkIdType> slabOf(n, -1);
  for (vtkIdType s = 0; s < count; ++s)
  {
    for (vtkIdType o = slabs.SlabBegin(s); o < slabs.SlabEnd(s); ++o)
    {
      failures += slabOf[order[o]] != -1 ? 1 : 0;
      slabOf[order[o]] = s;
    }
  }
  failures += std::count(slabOf.begin(), slabOf.end(), -1) > 0 ? 1 : 0;
  // Separation: some axis on which every slab lies more than the radius below the
  // slab after next.
  bool separated = false;
  for (int a = 0; a < 3 && !separated; ++a)
  {
    separated = true;
    for (vtkIdType s = 0; s + 2 < count; ++s)
    {
      double top = -1e300, bottom = 1e300;
      for (vtkIdType i = 0; i < n; ++i)
      {
        top = slabOf[i] == s ? std::max(top, xyz[3 * i + a]) : top;
        bottom = slabOf[i] == s + 2 ? std::min(bottom, xyz[3 * i + a]) : bottom;
      }
      separated = separated && bottom - top > radius;
    }
  }
  failures += separated ? 0 : 1;

  // The streamed walk: groups of 32 consecutive slots, as the filter visits them.
  int mismatches = 0;
  rbfknn::detail::NeighborScratch scratch;
  const rbfknn::detail::NeighborSearch& search = slabs.Search();
  for (vtkIdType s = 0; s < count; ++s)
  {
    slabs.Load(s);
    slabs.Load(s + 1);
    const vtkIdType begin = slabs.SlabBegin(s), end = slabs.SlabEnd(s);
    failures += slabs.LoadedBegin() == slabs.SlabBegin(std::max<vtkIdType>(0, s - 1)) ? 0 : 1;
    failures += slabs.LoadedEnd() == slabs.SlabEnd(std::min(count - 1, s + 1)) ? 0 : 1;
    for (vtkIdType o = begin; o < end; o += 32)
    {
      const int group = static_cast<int>(std::min<vtkIdType>(32, end - o));
      search.FindGroup(slabs.Sorted() + 3 * o, group, scratch,
        [&](int j, const std::vector<rbfknn::detail::Neighbor>& neighbors)
        {
          std::vector<double> found;
          for (const auto& neighbor : neighbors)
          {
            found.push_back(static_cast<double>(neighbor.Id));
            found.push_back(neighbor.Dist2);
          }
          mismatches += found == reference[order[o + j]] ? 0 : 1;
        });
    }
    slabs.Unload(s - 1);
  }
  failures += mismatches;
  // Every slab but the last two is unloaded: no whole page of theirs (slots and
  // locations) is resident.
  size_t resident = 0;
  for (vtkIdType s = 0; s + 2 < count; ++s)
  {
    resident += ResidentPages(slabs.Sorted() + 3 * slabs.SlabBegin(s),
      3 * sizeof(double) * (slabs.SlabEnd(s) - slabs.SlabBegin(s)));
    if (slabs.HasDuplicates())
    {
      resident += ResidentPages(slabs.LocationXYZ() + 3 * slabs.LocationBegin(s),
        3 * sizeof(double) * (slabs.LocationBegin(s + 1) - slabs.LocationBegin(s)));
    }
  }
  failures += resident == 0 ? 0 : 1;
  const bool enough = static_cast<size_t>(count) >= minimumSlabs;
  failures += enough ? 0 : 1;
  std::printf("%-10s %6lld points, %2lld slabs%s: %d neighbourhood(s) differ, %s, %zu unloaded "
              "page(s) resident\n",
    name, static_cast<long long>(n), static_cast<long long>(count), enough ? "" : " (TOO FEW)",
    mismatches, separated ? "separated" : "NOT SEPARATED", resident);
  return failures;
}
} // namespace

int TestRBFKNNSlabCloud(int, char*[])
{
  RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
  struct Case
  {
    const char* Name;
    Coordinates XYZ;
    double Radius;
    size_t MinimumSlabs;
  };
  std::vector<Case> cases;
  cases.push_back({ "sphere", Flatten(rbfknn_test::NoisySphere(40000, 1.0, 0.02, 3)), 0.1, 8 });
  cases.push_back({ "strip", Strip(30000, 5), 0.15, 20 });
  cases.push_back({ "clustered", Clustered(30000, 9), 0.2, 2 });
  cases.push_back({ "small", Flatten(rbfknn_test::NoisySphere(500, 1.0, 0.02, 4)), 0.3, 1 });
  const int k = 25;
  for (const Case& c : cases)
  {
    const auto reference = Reference(c.XYZ, c.Radius, k);
    for (int threads : { 1, 2, 4 })
    {
      vtkSMPTools::Initialize(threads);
      SlabCloud slabs(c.XYZ, c.Radius, k, nullptr, 1000);
      RBFKNN_CHECK(!slabs.HasDuplicates());
      RBFKNN_CHECK(Walk(c.Name, c.XYZ, slabs, reference, c.Radius, c.MinimumSlabs) == 0);
    }
  }
  vtkSMPTools::Initialize(0);

  // An empty cloud: one empty slab, which loads and unloads.
  const Coordinates none;
  SlabCloud empty(none, 0.1, k, nullptr, 1000);
  RBFKNN_CHECK(empty.NumberOfSlabs() == 1 && empty.Size() == 0 && !empty.HasDuplicates());
  empty.Load(0);
  empty.Unload(0);

  // Exact duplicates: the same neighbourhoods as the whole cloud's, whose locators also
  // hold each position once.
  Coordinates copied = cases[0].XYZ;
  for (size_t i = 0; i < cases[0].XYZ.size() / 3; i += 37)
  {
    copied.insert(copied.end(), cases[0].XYZ.begin() + 3 * i, cases[0].XYZ.begin() + 3 * i + 3);
  }
  Coordinates run = cases[0].XYZ, far = cases[0].XYZ;
  for (int c = 0; c < 20000; ++c)
  {
    run.insert(run.end(), cases[0].XYZ.begin() + 3 * 777, cases[0].XYZ.begin() + 3 * 778);
    far.insert(far.end(), { 3.0, 0.0, 0.0 });
  }
  for (const Case& c : { Case{ "copies", copied, 0.1, 8 }, Case{ "run", run, 0.1, 8 },
         Case{ "far run", far, 0.1, 8 } })
  {
    const auto reference = Reference(c.XYZ, c.Radius, k);
    for (int threads : { 1, 2, 4 })
    {
      vtkSMPTools::Initialize(threads);
      SlabCloud slabs(c.XYZ, c.Radius, k, nullptr, 1000);
      RBFKNN_CHECK(slabs.HasDuplicates());
      RBFKNN_CHECK(Walk(c.Name, c.XYZ, slabs, reference, c.Radius, c.MinimumSlabs) == 0);
    }
  }
  vtkSMPTools::Initialize(0);
  return EXIT_SUCCESS;
}
