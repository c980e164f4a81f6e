// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * RBFKNN's speed benchmark: both filters against VTK's own point filters in the same
 * run, on generated noisy surface samples and on any PLY given on the command line.
 *
 *   RBFKNNBenchmark [--sizes 40000,400000,4000000] [--repeats 5] [--full]
 *                   [--only smooth|decimate] [--ours-only] [file.ply ...]
 *
 * For each cloud it times (median of --repeats runs; one run when a run takes over
 * 10 s) our smoothing (k = 25, 1 iteration) and vtkPointSmoothingFilter (k = 25, 1
 * iteration), our decimation and vtkVoxelGrid on 50^3, 400^3 and 1000^3, all with the
 * same thread count (vtkSMPTools' STDThread backend, every core; our filters also on 1
 * thread), and, when nanoflann is available, a pure k-nearest-neighbour pass (k = 25,
 * spatially sorted queries, index build included): the floor of any k-NN method.
 * Peak memory is the largest resident-set growth seen during the runs of a case.
 * Slow VTK cases are skipped unless --full: vtkPointSmoothingFilter beyond 500,000
 * points and vtkVoxelGrid beyond 1e8 bins (it allocates every bin).
 */
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPointSmoothingFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkVoxelGrid.h"

#if RBFKNN_HAVE_NANOFLANN
#include <nanoflann.hpp>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

/// Resident set size of this process in bytes.
double ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// Samples the resident set every millisecond while alive; Peak() is the growth.
class MemoryWatch
{
public:
  MemoryWatch()
    : Base(ResidentBytes())
    , Max(Base)
    , Thread(
        [this]()
        {
          while (!this->Stop)
          {
            const double now = ResidentBytes();
            double seen = this->Max.load();
            while (now > seen && !this->Max.compare_exchange_weak(seen, now))
            {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
        })
  {
  }
  ~MemoryWatch()
  {
    this->Stop = true;
    this->Thread.join();
  }
  double PeakMiB() const { return (this->Max.load() - this->Base) / (1024.0 * 1024.0); }

private:
  double Base;
  std::atomic<double> Max;
  std::atomic<bool> Stop{ false };
  std::thread Thread;
};

struct Timing
{
  double Seconds = -1.0; // median; < 0: not run
  double PeakMiB = 0.0;
  vtkIdType Output = 0;
};

/// Median time of up to `repeats` runs of `work` (one run when it takes over 10 s).
Timing Measure(int repeats, const std::function<vtkIdType()>& work)
{
  Timing timing;
  std::vector<double> times;
  MemoryWatch watch;
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = Clock::now();
    timing.Output = work();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    if (times.back() > 10.0)
    {
      break;
    }
  }
  std::sort(times.begin(), times.end());
  timing.Seconds = times[times.size() / 2];
  timing.PeakMiB = watch.PeakMiB();
  return timing;
}

/// A noisy sample of a closed surface with fine detail: a sphere with bumps of three
/// frequencies, Gaussian noise of 0.5% of the bounding-box diagonal, in random order.
vtkSmartPointer<vtkPolyData> NoisySurface(vtkIdType n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  const double sigma = 0.005 * 2.0 * 1.15 * std::sqrt(3.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double theta = std::acos(2.0 * uniform(rng) - 1.0), phi = 2.0 * M_PI * uniform(rng);
    const double r = 1.0 + 0.08 * std::sin(5 * theta) * std::sin(4 * phi) +
      0.03 * std::sin(17 * theta) * std::cos(13 * phi) + 0.01 * std::sin(41 * phi);
    double p[3] = { r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
      r * std::cos(theta) };
    for (double& c : p)
    {
      c += sigma * gauss(rng);
    }
    xyz->SetTuple(i, p);
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

#if RBFKNN_HAVE_NANOFLANN
struct CloudAdaptor
{
  const double* P;
  size_t N;
  size_t kdtree_get_point_count() const { return this->N; }
  double kdtree_get_pt(size_t i, size_t d) const { return this->P[3 * i + d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false;
  }
};

/// The floor: k nearest neighbours of every point, queries in Morton order.
vtkIdType NanoflannPass(vtkPolyData* cloud, int k)
{
  auto* data = vtkDoubleArray::SafeDownCast(cloud->GetPoints()->GetData());
  const vtkIdType n = cloud->GetNumberOfPoints();
  CloudAdaptor adaptor{ data->GetPointer(0), static_cast<size_t>(n) };
  using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
      CloudAdaptor, 3>;
  Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  // Spatially sorted queries: the tree's own leaf order.
  const auto& order = tree.vAcc;
  std::atomic<vtkIdType> found{ 0 };
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      std::vector<unsigned int> ids(k);
      std::vector<double> d2(k);
      vtkIdType local = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        local += static_cast<vtkIdType>(
          tree.knnSearch(adaptor.P + 3 * order[i], k, ids.data(), d2.data()));
      }
      found += local;
    });
  return found.load();
}
#endif

struct Cloud
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Data;
};

std::string Seconds(double s)
{
  char text[32];
  if (s < 0)
  {
    return "skipped";
  }
  if (s < 1.0)
  {
    std::snprintf(text, sizeof(text), "%.1f ms", s * 1e3);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.2f s", s);
  }
  return text;
}

std::string Ratio(double a, double b)
{
  char text[32];
  if (a < 0 || b < 0)
  {
    return "-";
  }
  std::snprintf(text, sizeof(text), "%.2fx", a / b);
  return text;
}

std::string Rate(vtkIdType n, double s)
{
  char text[32];
  if (s <= 0)
  {
    return "-";
  }
  std::snprintf(text, sizeof(text), "%.2f M/s", n / s / 1e6);
  return text;
}

void SetThreads(int threads)
{
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<vtkIdType> sizes{ 40000, 400000, 4000000 };
  int repeats = 5;
  bool full = false;
  bool oursOnly = false; // for profiling: no VTK filters, no floor
  std::string only;      // "smooth" or "decimate": that work alone
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--sizes" && a + 1 < argc)
    {
      sizes.clear();
      std::stringstream list(argv[++a]);
      for (std::string item; std::getline(list, item, ',');)
      {
        sizes.push_back(std::atoll(item.c_str()));
      }
    }
    else if (arg == "--repeats" && a + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++a]));
    }
    else if (arg == "--full")
    {
      full = true;
    }
    else if (arg == "--ours-only")
    {
      oursOnly = true;
    }
    else if (arg == "--only" && a + 1 < argc)
    {
      only = argv[++a];
    }
    else if (arg == "-h" || arg == "--help")
    {
      std::printf("usage: %s [--sizes N,N,...] [--repeats R] [--full] [--only smooth|decimate] "
                  "[--ours-only] [file.ply ...]\n",
        argv[0]);
      return EXIT_SUCCESS;
    }
    else
    {
      files.push_back(arg);
    }
  }

  std::vector<Cloud> clouds;
  for (vtkIdType n : sizes)
  {
    clouds.push_back({ "noisy surface " + std::to_string(n / 1000) + "K", NoisySurface(n, 7) });
  }
  for (const auto& file : files)
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    if (reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::fprintf(stderr, "%s: no points, skipped\n", file.c_str());
      continue;
    }
    // The points alone, in double, as a scan's cloud.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->DeepCopy(reader->GetOutput()->GetPoints());
    auto cloud = vtkSmartPointer<vtkPolyData>::New();
    cloud->SetPoints(points);
    clouds.push_back({ file.substr(file.find_last_of('/') + 1), cloud });
  }

  const int threads = static_cast<int>(std::thread::hardware_concurrency());
  std::printf("RBFKNN benchmark: %d thread(s) (vtkSMPTools STDThread) unless noted, "
              "median of %d runs (1 when a run takes over 10 s)%s\n\n",
    threads, repeats,
#if RBFKNN_HAVE_NANOFLANN
    ""
#else
    "; nanoflann not found: no k-NN floor"
#endif
  );
  std::printf("| cloud | points | work | RBFKNN, 1 thread | RBFKNN, %d threads | speed-up | "
              "RBFKNN points/s | VTK filter, %d threads | VTK / RBFKNN | k-NN floor | "
              "RBFKNN / floor | RBFKNN peak memory | VTK peak memory |\n",
    threads, threads);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");

  for (const auto& cloud : clouds)
  {
    const vtkIdType n = cloud.Data->GetNumberOfPoints();
    const double inputMiB = 3.0 * 8.0 * n / (1024.0 * 1024.0);
    // Smoothing.
    if (only.empty() || only == "smooth")
    {
      vtkNew<vtkRBFKNNSmoothFilter> smooth;
      smooth->SetInputData(cloud.Data);
      auto ours = [&]()
      {
        smooth->Modified();
        smooth->Update();
        return smooth->GetOutput()->GetNumberOfPoints();
      };
      SetThreads(1);
      const Timing ours1 = Measure(repeats, ours);
      SetThreads(threads);
      const Timing oursN = Measure(repeats, ours);
      Timing theirs;
      if (!oursOnly && (full || n <= 500000))
      {
        vtkNew<vtkPointSmoothingFilter> vtkSmooth;
        vtkSmooth->SetInputData(cloud.Data);
        vtkSmooth->SetNeighborhoodSize(25);
        vtkSmooth->SetNumberOfIterations(1);
        theirs = Measure(repeats,
          [&]()
          {
            vtkSmooth->Modified();
            vtkSmooth->Update();
            return vtkSmooth->GetOutput()->GetNumberOfPoints();
          });
      }
      Timing floor;
#if RBFKNN_HAVE_NANOFLANN
      if (!oursOnly)
      {
        floor = Measure(repeats, [&]() { return NanoflannPass(cloud.Data, 25); });
      }
#endif
      std::printf("| %s | %lld | smooth k=25, 1 it. | %s | %s | %s | %s | %s | %s | %s | %s | "
                  "%.0f MiB (input %.0f MiB) | %s |\n",
        cloud.Name.c_str(), static_cast<long long>(n), Seconds(ours1.Seconds).c_str(),
        Seconds(oursN.Seconds).c_str(), Ratio(ours1.Seconds, oursN.Seconds).c_str(),
        Rate(n, oursN.Seconds).c_str(), Seconds(theirs.Seconds).c_str(),
        Ratio(theirs.Seconds, oursN.Seconds).c_str(), Seconds(floor.Seconds).c_str(),
        Ratio(oursN.Seconds, floor.Seconds).c_str(), oursN.PeakMiB, inputMiB,
        theirs.Seconds < 0 ? "-"
                           : (std::to_string(static_cast<int>(theirs.PeakMiB)) + " MiB").c_str());
      std::fflush(stdout);
    }

    // Decimation.
    for (int d : { 50, 400, 1000 })
    {
      if (!only.empty() && only != "decimate")
      {
        break;
      }
      vtkNew<vtkGridDecimatePoints> decimate;
      decimate->SetInputData(cloud.Data);
      decimate->SetGridResolution(d, d, d);
      auto oursDecimate = [&]()
      {
        decimate->Modified();
        decimate->Update();
        return decimate->GetOutput()->GetNumberOfPoints();
      };
      SetThreads(1);
      const Timing dec1 = Measure(repeats, oursDecimate);
      SetThreads(threads);
      const Timing decN = Measure(repeats, oursDecimate);
      Timing voxel;
      if (!oursOnly && (full || static_cast<double>(d) * d * d <= 1e8))
      {
        vtkNew<vtkVoxelGrid> grid;
        grid->SetInputData(cloud.Data);
        grid->SetConfigurationStyleToManual();
        grid->SetDivisions(d, d, d);
        voxel = Measure(repeats,
          [&]()
          {
            grid->Modified();
            grid->Update();
            return grid->GetOutput()->GetNumberOfPoints();
          });
      }
      std::printf("| %s | %lld | decimate %d^3 (%lld out) | %s | %s | %s | %s | %s | %s | - | - | "
                  "%.0f MiB | %s |\n",
        cloud.Name.c_str(), static_cast<long long>(n), d, static_cast<long long>(decN.Output),
        Seconds(dec1.Seconds).c_str(), Seconds(decN.Seconds).c_str(),
        Ratio(dec1.Seconds, decN.Seconds).c_str(), Rate(n, decN.Seconds).c_str(),
        Seconds(voxel.Seconds).c_str(), Ratio(voxel.Seconds, decN.Seconds).c_str(), decN.PeakMiB,
        voxel.Seconds < 0 ? "-"
                          : (std::to_string(static_cast<int>(voxel.PeakMiB)) + " MiB").c_str());
      std::fflush(stdout);
    }
  }
  std::printf("\nVTK filter: vtkPointSmoothingFilter (NeighborhoodSize 25, 1 iteration) for "
              "smoothing, vtkVoxelGrid (manual divisions) for decimation; \"skipped\": pass "
              "--full.\n");
  return EXIT_SUCCESS;
}
