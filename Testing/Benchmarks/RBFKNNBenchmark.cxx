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
 * Each case runs in a process of its own (the program calls itself with --case), and
 * its peak memory is the growth of its resident high-water mark over the loaded cloud.
 * Slow VTK cases are skipped unless --full: vtkPointSmoothingFilter beyond 500,000
 * points and vtkVoxelGrid beyond 1e8 bins (it allocates every bin).
 */
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPointSmoothingFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkVersion.h"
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
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

/// Resident set size of this process in MiB.
double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

/// This process's resident high-water mark in MiB.
double PeakResidentMiB()
{
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

struct Timing
{
  double Seconds = -1.0; // median; < 0: not run
  double PeakMiB = 0.0;  // the resident set's growth over the cloud's own footprint
  vtkIdType Output = 0;
};

/// Median time of up to `repeats` runs of `work` (one run when it takes over 10 s).
Timing Measure(int repeats, const std::function<vtkIdType()>& work)
{
  Timing timing;
  std::vector<double> times;
  const double before = ResidentMiB();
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
  timing.PeakMiB = PeakResidentMiB() - before;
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

/// "surface:N" (a generated sample of N points) or a PLY file: its points, in double.
vtkSmartPointer<vtkPolyData> LoadCloud(const std::string& spec)
{
  if (spec.rfind("surface:", 0) == 0)
  {
    return NoisySurface(std::atoll(spec.c_str() + 8), 7);
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(spec.c_str());
  reader->Update();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  if (reader->GetOutput()->GetPoints())
  {
    points->DeepCopy(reader->GetOutput()->GetPoints());
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

void SetThreads(int threads)
{
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);
}

/// Median time of `repeats` updates of a filter of class F set up by `setup`.
template <typename F, typename Setup>
Timing TimeFilter(vtkPolyData* cloud, int repeats, Setup&& setup)
{
  vtkNew<F> filter;
  filter->SetInputData(cloud);
  setup(filter.GetPointer());
  return Measure(repeats,
    [&]()
    {
      filter->Modified();
      filter->Update();
      return filter->GetOutputDataObject(0)
        ? vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints()
        : 0;
    });
}

/**
 * Child mode: time one work on one cloud and print "RESULT seconds output peak". Each
 * case runs in a process of its own so that its peak memory is its own.
 */
int RunCase(const std::string& work, const std::string& spec, int threads, int repeats, int d)
{
  auto cloud = LoadCloud(spec);
  SetThreads(threads);
  Timing timing;
  if (work == "smooth")
  {
    timing = TimeFilter<vtkRBFKNNSmoothFilter>(cloud, repeats, [](vtkRBFKNNSmoothFilter*) {});
  }
  else if (work == "vtk-smooth")
  {
    timing = TimeFilter<vtkPointSmoothingFilter>(cloud, repeats,
      [](vtkPointSmoothingFilter* f)
      {
        f->SetNeighborhoodSize(25);
        f->SetNumberOfIterations(1);
      });
  }
  else if (work == "decimate")
  {
    timing = TimeFilter<vtkGridDecimatePoints>(
      cloud, repeats, [d](vtkGridDecimatePoints* f) { f->SetGridResolution(d, d, d); });
  }
  else if (work == "vtk-voxel")
  {
    timing = TimeFilter<vtkVoxelGrid>(cloud, repeats,
      [d](vtkVoxelGrid* f)
      {
        f->SetConfigurationStyleToManual();
        f->SetDivisions(d, d, d);
      });
  }
#if RBFKNN_HAVE_NANOFLANN
  else if (work == "floor")
  {
    timing = Measure(repeats, [&]() { return NanoflannPass(cloud, 25); });
  }
#endif
  else
  {
    std::fprintf(stderr, "unknown work %s\n", work.c_str());
    return EXIT_FAILURE;
  }
  std::printf("RESULT %.9g %lld %.3f %lld\n", timing.Seconds, static_cast<long long>(timing.Output),
    timing.PeakMiB, static_cast<long long>(cloud->GetNumberOfPoints()));
  return EXIT_SUCCESS;
}

/// Parent mode: run one case in a child process.
Timing Spawn(const std::string& self, const std::string& work, const std::string& spec, int threads,
  int repeats, int d, vtkIdType* points = nullptr)
{
  std::string command = "'" + self + "' --case " + work + " --cloud '" + spec + "' --threads " +
    std::to_string(threads) + " --repeats " + std::to_string(repeats) + " --grid " +
    std::to_string(d);
  Timing timing;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  char line[512];
  while (pipe && std::fgets(line, sizeof(line), pipe.get()))
  {
    long long output = 0, n = 0;
    if (std::sscanf(
          line, "RESULT %lf %lld %lf %lld", &timing.Seconds, &output, &timing.PeakMiB, &n) == 4)
    {
      timing.Output = output;
      if (points)
      {
        *points = n;
      }
    }
  }
  return timing;
}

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

std::string Memory(const Timing& t)
{
  if (t.Seconds < 0)
  {
    return "-";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f MiB", t.PeakMiB);
  return text;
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
  std::string caseWork, caseCloud;
  int caseThreads = 1, caseGrid = 50;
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
    else if (arg == "--case" && a + 1 < argc)
    {
      caseWork = argv[++a];
    }
    else if (arg == "--cloud" && a + 1 < argc)
    {
      caseCloud = argv[++a];
    }
    else if (arg == "--threads" && a + 1 < argc)
    {
      caseThreads = std::atoi(argv[++a]);
    }
    else if (arg == "--grid" && a + 1 < argc)
    {
      caseGrid = std::atoi(argv[++a]);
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
  if (!caseWork.empty())
  {
    return RunCase(caseWork, caseCloud, caseThreads, repeats, caseGrid);
  }

  std::vector<std::pair<std::string, std::string>> clouds; // name, spec
  for (vtkIdType n : sizes)
  {
    clouds.emplace_back(
      "noisy surface " + std::to_string(n / 1000) + "K", "surface:" + std::to_string(n));
  }
  for (const auto& file : files)
  {
    clouds.emplace_back(file.substr(file.find_last_of('/') + 1), file);
  }

  const std::string self = argv[0];
  const int threads = static_cast<int>(std::thread::hardware_concurrency());
  std::string cpu = "unknown CPU";
  {
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
    {
      if (line.rfind("model name", 0) == 0)
      {
        cpu = line.substr(line.find(':') + 2);
        break;
      }
    }
  }
  std::printf("RBFKNN benchmark on %s, %d thread(s) (vtkSMPTools STDThread) unless noted, VTK %s; "
              "median of %d runs (1 when a run takes over 10 s); each case in its own process, "
              "peak memory = its resident-set growth over the loaded cloud%s\n\n",
    cpu.c_str(), threads, vtkVersion::GetVTKVersion(), repeats,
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
    if (only.empty() || only == "smooth")
    {
      vtkIdType n = 0;
      const Timing ours1 = Spawn(self, "smooth", cloud.second, 1, repeats, 0, &n);
      const Timing oursN = Spawn(self, "smooth", cloud.second, threads, repeats, 0);
      Timing theirs, floor;
      if (!oursOnly && (full || n <= 500000))
      {
        theirs = Spawn(self, "vtk-smooth", cloud.second, threads, repeats, 0);
      }
#if RBFKNN_HAVE_NANOFLANN
      if (!oursOnly)
      {
        floor = Spawn(self, "floor", cloud.second, threads, repeats, 0);
      }
#endif
      std::printf("| %s | %lld | smooth k=25, 1 it. | %s | %s | %s | %s | %s | %s | %s | %s | %s "
                  "(input %.0f MiB) | %s |\n",
        cloud.first.c_str(), static_cast<long long>(n), Seconds(ours1.Seconds).c_str(),
        Seconds(oursN.Seconds).c_str(), Ratio(ours1.Seconds, oursN.Seconds).c_str(),
        Rate(n, oursN.Seconds).c_str(), Seconds(theirs.Seconds).c_str(),
        Ratio(theirs.Seconds, oursN.Seconds).c_str(), Seconds(floor.Seconds).c_str(),
        Ratio(oursN.Seconds, floor.Seconds).c_str(), Memory(oursN).c_str(),
        3.0 * 8.0 * n / 1048576.0, Memory(theirs).c_str());
      std::fflush(stdout);
    }
    if (only.empty() || only == "decimate")
    {
      for (int d : { 50, 400, 1000 })
      {
        vtkIdType n = 0;
        const Timing dec1 = Spawn(self, "decimate", cloud.second, 1, repeats, d, &n);
        const Timing decN = Spawn(self, "decimate", cloud.second, threads, repeats, d);
        Timing voxel;
        if (!oursOnly && (full || static_cast<double>(d) * d * d <= 1e8))
        {
          voxel = Spawn(self, "vtk-voxel", cloud.second, threads, repeats, d);
        }
        std::printf("| %s | %lld | decimate %d^3 (%lld out) | %s | %s | %s | %s | %s | %s | - | "
                    "- | %s | %s |\n",
          cloud.first.c_str(), static_cast<long long>(n), d, static_cast<long long>(decN.Output),
          Seconds(dec1.Seconds).c_str(), Seconds(decN.Seconds).c_str(),
          Ratio(dec1.Seconds, decN.Seconds).c_str(), Rate(n, decN.Seconds).c_str(),
          Seconds(voxel.Seconds).c_str(), Ratio(voxel.Seconds, decN.Seconds).c_str(),
          Memory(decN).c_str(), Memory(voxel).c_str());
        std::fflush(stdout);
      }
    }
  }
  std::printf("\nVTK filter: vtkPointSmoothingFilter (NeighborhoodSize 25, 1 iteration) for "
              "smoothing, vtkVoxelGrid (manual divisions) for decimation. \"skipped\": "
              "vtkPointSmoothingFilter beyond 500,000 points and vtkVoxelGrid beyond 1e8 bins, "
              "unless --full.\n");
  return EXIT_SUCCESS;
}
