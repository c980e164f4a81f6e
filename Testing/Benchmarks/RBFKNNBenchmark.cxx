// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * RBFKNN's speed benchmark: both filters against VTK's own point filters in the same
 * run, on generated noisy surface samples and on any PLY given on the command line.
 *
 *   RBFKNNBenchmark [--sizes 40000,400000,4000000] [--repeats 5] [--rounds 3] [--warmup 1]
 *                   [--min-time 0.5] [--full] [--only smooth|decimate] [--ours-only]
 *                   [file.ply ...]
 *   RBFKNNBenchmark --adversarial [--sizes 200000] [--repeats 3] [--timeout 600]
 *
 * For each cloud it times (the median of --repeats runs, and more until the timed
 * runs add up to --min-time seconds, after --warmup untimed ones; one run, the first,
 * when a run takes over 10 s) our smoothing (k = 25, 1 iteration) and
 * vtkPointSmoothingFilter (k = 25, 1 iteration), our decimation and vtkVoxelGrid on
 * 50^3, 400^3 and 1000^3, all with the same thread count (vtkSMPTools' STDThread
 * backend, every core; our filters also on 1 thread), and, when nanoflann is
 * available, a pure k-nearest-neighbour pass (k = 25, spatially sorted queries, index
 * build included): the floor of any k-NN method.
 * Each case runs in a process of its own (the program calls itself with --case), and
 * its peak memory is the growth of its resident high-water mark over the loaded cloud.
 * The cases of a table row (ours and the peers on one cloud) take turns, --rounds
 * times, and each reports the median of its rounds: a slow spell of the machine falls
 * on every case of the row, not on one, so the row's ratios hold still.
 * Slow VTK cases are skipped unless --full: vtkPointSmoothingFilter beyond 500,000
 * points and vtkVoxelGrid beyond 1e8 bins (it allocates every bin).
 *
 * --adversarial: the clouds real scans produce that could make a filter quadratic
 * (Documentation/Robustness.md), each against the noisy surface of the same size:
 * exact duplicates (n / m locations of the surface, m copies each, shuffled, for m
 * from 2 to 100,000), the surface quantized to a lattice (a file format's fixed
 * point), half the points in a ball of radius 1e-4 off the surface, everything but
 * one far point in a ball of radius 1e-3, a line and a plane (uniform, no noise).
 * Each runs our smoothing in both mapping modes and our decimation (50^3) on both
 * search strategies (Binning, and Locator with the default vtkKdTreePointLocator), on all
 * cores, and prints the median time and peak memory with their ratios to the
 * surface's. A case that exceeds --timeout seconds is stopped and reported as such.
 */
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNPointCloudAlgorithm.h"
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
#include "RBFKNNNanoflannCloud.h"
#include <nanoflann.hpp>
#endif
#if RBFKNN_HAVE_PCL
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif
#if RBFKNN_HAVE_CGAL
#include <CGAL/Simple_cartesian.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/version_macros.h>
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

/**
 * The untimed executions before the timed ones in every case (--warmup; passed on to
 * the case's process). In a fresh process the first execution faults in every buffer
 * (a 400K-point decimation at 50^3: 3,300 faults, 40-66 ms against 12-20), and on two
 * threads the next one or two are slow too: glibc's malloc adapts its mapping
 * threshold (200 faults in the second), and this VM's second core, idle while the
 * cloud was made, takes tens of milliseconds to run at full speed
 * (Documentation/Performance.md, "Decimation"). The median of five would then be a
 * warming run on two threads and a settled one on one.
 */
int WarmupRuns = 1;

/**
 * The least time the timed runs of a case add up to (--min-time; passed on too): runs
 * are added, up to 1,000, until they do. On this VM the second core is sometimes
 * taken away for a spell of tens of milliseconds (a 400K-point decimation on two
 * threads: four runs in a row at 18.4-19.2 ms, its one-thread time, then 10.6 ms); five
 * runs of 12 ms fit in such a spell, and their median with them.
 */
double MinimumSeconds = 0.5;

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
  double Seconds = -1.0;    // median; < 0: not run
  double PeakMiB = 0.0;     // the resident set's growth over the cloud's own footprint
  double Candidates = -1.0; // our filters: GetNumberOfCandidatesExamined() of the last run
  vtkIdType Output = 0;
};

/// Median time of `repeats` runs of `work` or more (MinimumSeconds) after WarmupRuns
/// untimed ones (one run, the first, when it takes over 10 s); `prepare`, when given,
/// runs untimed before each run (a peer that edits its input).
Timing Measure(int repeats, const std::function<vtkIdType()>& work,
  const std::function<void()>& prepare = nullptr)
{
  Timing timing;
  std::vector<double> times;
  const double before = ResidentMiB();
  const auto run = [&]()
  {
    if (prepare)
    {
      prepare();
    }
    const auto start = Clock::now();
    timing.Output = work();
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  for (int w = 0; w < WarmupRuns && times.empty(); ++w)
  {
    const double seconds = run();
    if (seconds > 10.0)
    {
      times.push_back(seconds); // the one run
    }
  }
  double timed = 0.0;
  for (int r = 0; (r < repeats || timed < MinimumSeconds) && r < 1000 &&
       (times.empty() || times.back() <= 10.0);
       ++r)
  {
    times.push_back(run());
    timed += times.back();
  }
  std::sort(times.begin(), times.end());
  timing.Seconds = times[times.size() / 2];
  timing.PeakMiB = PeakResidentMiB() - before;
  return timing;
}

/// A cloud of n points, point i at f(i, rng) (3 doubles).
template <typename F>
vtkSmartPointer<vtkPolyData> GeneratedCloud(vtkIdType n, unsigned seed, F&& f)
{
  std::mt19937_64 rng(seed);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    f(i, rng, p);
    xyz->SetTuple(i, p);
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

/// A noisy sample of a closed surface with fine detail: a sphere with bumps of three
/// frequencies, Gaussian noise of 0.5% of the bounding-box diagonal, in random order.
vtkSmartPointer<vtkPolyData> NoisySurface(vtkIdType n, unsigned seed)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double sigma = 0.005 * 2.0 * 1.15 * std::sqrt(3.0);
  return GeneratedCloud(n, seed,
    [&](vtkIdType, std::mt19937_64& rng, double* p)
    {
      const double theta = std::acos(2.0 * uniform(rng) - 1.0), phi = 2.0 * M_PI * uniform(rng);
      const double r = 1.0 + 0.08 * std::sin(5 * theta) * std::sin(4 * phi) +
        0.03 * std::sin(17 * theta) * std::cos(13 * phi) + 0.01 * std::sin(41 * phi);
      p[0] = r * std::sin(theta) * std::cos(phi);
      p[1] = r * std::sin(theta) * std::sin(phi);
      p[2] = r * std::cos(theta);
      for (int a = 0; a < 3; ++a)
      {
        p[a] += sigma * gauss(rng);
      }
    });
}

#if RBFKNN_HAVE_NANOFLANN
/// The floor: k nearest neighbours of every point, queries in Morton order.
vtkIdType NanoflannPass(vtkPolyData* cloud, int k)
{
  auto* data = vtkDoubleArray::SafeDownCast(cloud->GetPoints()->GetData());
  const vtkIdType n = cloud->GetNumberOfPoints();
  NanoflannCloud adaptor{ data->GetPointer(0), static_cast<size_t>(n) };
  using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, NanoflannCloud>,
      NanoflannCloud, 3>;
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

/// The per-axis extent of a cloud's points: lo[3], range[3].
void Extent(vtkPolyData* cloud, double lo[3], double range[3])
{
  double b[6];
  cloud->GetPoints()->GetBounds(b);
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = b[2 * a];
    range[a] = b[2 * a + 1] - b[2 * a];
  }
}

#if RBFKNN_HAVE_PCL
/// PCL's VoxelGrid (the centroid of each occupied voxel) with d voxels along each axis
/// of the bounding box, as our grid has d intervals an axis. Input conversion untimed.
Timing PclVoxelGrid(vtkPolyData* cloud, int d, int repeats)
{
  auto input = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const vtkIdType n = cloud->GetNumberOfPoints();
  input->resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    (*input)[i] =
      pcl::PointXYZ(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  double lo[3], range[3];
  Extent(cloud, lo, range);
  pcl::PointCloud<pcl::PointXYZ> output;
  return Measure(repeats,
    [&]()
    {
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      grid.setInputCloud(input);
      grid.setLeafSize(static_cast<float>(std::max(range[0], 1e-30) / d),
        static_cast<float>(std::max(range[1], 1e-30) / d),
        static_cast<float>(std::max(range[2], 1e-30) / d));
      grid.filter(output);
      return static_cast<vtkIdType>(output.size());
    });
}
#endif

#if RBFKNN_HAVE_CGAL
/// CGAL's grid_simplify_point_set (one point per occupied cube) with cubes of the
/// largest of our grid spacings. It removes points from its input: each run gets a
/// fresh copy, untimed.
Timing CgalGridSimplify(vtkPolyData* cloud, int d, int repeats)
{
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  const vtkIdType n = cloud->GetNumberOfPoints();
  std::vector<Point> input, work;
  input.reserve(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    input.emplace_back(p[0], p[1], p[2]);
  }
  double lo[3], range[3];
  Extent(cloud, lo, range);
  const double epsilon = std::max({ range[0], range[1], range[2], 1e-30 }) / d;
  return Measure(
    repeats,
    [&]()
    {
      work.erase(CGAL::grid_simplify_point_set(work, epsilon), work.end());
      return static_cast<vtkIdType>(work.size());
    },
    [&]() { work = input; });
}
#endif

/**
 * The adversarial clouds of --adversarial (see the file documentation), n points each:
 * "dup:n:m", "lattice:n:h", "halfball:n", "farball:n", "line:n", "plane:n".
 */
vtkSmartPointer<vtkPolyData> AdversarialCloud(const std::string& kind, vtkIdType n, double arg)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A point uniform in the ball of radius r around c.
  auto inBall = [&u](std::mt19937_64& rng, const double c[3], double r, double* p)
  {
    double d[3], d2;
    do
    {
      for (double& a : d)
      {
        a = 2.0 * u(rng) - 1.0;
      }
      d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    } while (d2 > 1.0);
    for (int a = 0; a < 3; ++a)
    {
      p[a] = c[a] + r * d[a];
    }
  };
  if (kind == "dup")
  {
    const vtkIdType copies = std::max<vtkIdType>(1, static_cast<vtkIdType>(arg));
    auto locations = NoisySurface(std::max<vtkIdType>(1, n / copies), 7);
    const vtkIdType m = locations->GetNumberOfPoints();
    std::vector<vtkIdType> which(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      which[i] = i % m;
    }
    std::shuffle(which.begin(), which.end(), std::mt19937_64(8));
    return GeneratedCloud(
      n, 9, [&](vtkIdType i, std::mt19937_64&, double* p) { locations->GetPoint(which[i], p); });
  }
  if (kind == "lattice")
  {
    auto surface = NoisySurface(n, 7);
    return GeneratedCloud(n, 9,
      [&](vtkIdType i, std::mt19937_64&, double* p)
      {
        surface->GetPoint(i, p);
        for (int a = 0; a < 3; ++a)
        {
          p[a] = arg * std::round(p[a] / arg);
        }
      });
  }
  if (kind == "halfball")
  {
    auto surface = NoisySurface(n - n / 2, 7);
    const double centre[3] = { 0.0, 0.0, 1.3 };
    return GeneratedCloud(n, 9,
      [&](vtkIdType i, std::mt19937_64& rng, double* p)
      {
        if (i % 2 == 0)
        {
          surface->GetPoint(i / 2, p);
        }
        else
        {
          inBall(rng, centre, 1e-4, p);
        }
      });
  }
  if (kind == "farball")
  {
    const double centre[3] = { 0.0, 0.0, 0.0 };
    return GeneratedCloud(n, 9,
      [&](vtkIdType i, std::mt19937_64& rng, double* p)
      {
        if (i == n / 2)
        {
          p[0] = 1000.0;
          p[1] = p[2] = 0.0;
        }
        else
        {
          inBall(rng, centre, 1e-3, p);
        }
      });
  }
  if (kind == "line")
  {
    return GeneratedCloud(
      n, 9, [&](vtkIdType, std::mt19937_64& rng, double* p) { p[0] = p[1] = p[2] = u(rng); });
  }
  if (kind == "plane")
  {
    return GeneratedCloud(n, 9,
      [&](vtkIdType, std::mt19937_64& rng, double* p)
      {
        p[0] = u(rng);
        p[1] = u(rng);
        p[2] = 0.0;
      });
  }
  return nullptr;
}

/// "surface:N" (a generated sample of N points), an adversarial cloud "kind:N[:arg]"
/// or a PLY file: its points, in double.
vtkSmartPointer<vtkPolyData> LoadCloud(const std::string& spec)
{
  if (spec.rfind("surface:", 0) == 0)
  {
    return NoisySurface(std::atoll(spec.c_str() + 8), 7);
  }
  const size_t colon = spec.find(':');
  if (colon != std::string::npos && spec.find('/') == std::string::npos)
  {
    const char* rest = spec.c_str() + colon + 1;
    char* end = nullptr;
    const vtkIdType n = std::strtoll(rest, &end, 10);
    const double arg = (end && *end == ':') ? std::atof(end + 1) : 0.0;
    if (auto cloud = AdversarialCloud(spec.substr(0, colon), n, arg))
    {
      return cloud;
    }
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
  Timing timing = Measure(repeats,
    [&]()
    {
      filter->Modified();
      filter->Update();
      return filter->GetOutputDataObject(0)
        ? vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints()
        : 0;
    });
  if (auto* ours = vtkRBFKNNPointCloudAlgorithm::SafeDownCast(filter))
  {
    timing.Candidates = static_cast<double>(ours->GetNumberOfCandidatesExamined());
  }
  return timing;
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
    // The paper's mapping: the Tangent Plane default has its own case below.
    timing = TimeFilter<vtkRBFKNNSmoothFilter>(cloud, repeats,
      [](vtkRBFKNNSmoothFilter* f)
      {
        f->SetMappingModeToDistance();
        f->SetNumberOfIterations(1); // one pass, against one k-NN pass
      });
  }
  else if (work == "smooth-tangent")
  {
    timing = TimeFilter<vtkRBFKNNSmoothFilter>(cloud, repeats,
      [](vtkRBFKNNSmoothFilter* f)
      {
        f->SetMappingModeToTangentPlane();
        f->SetNumberOfIterations(1);
      });
  }
  else if (work == "decimate-locator")
  {
    timing = TimeFilter<vtkGridDecimatePoints>(cloud, repeats,
      [d](vtkGridDecimatePoints* f)
      {
        f->SetGridResolution(d, d, d);
        f->SetSearchStrategyToLocator();
      });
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
#if RBFKNN_HAVE_PCL
  else if (work == "pcl-voxel")
  {
    timing = PclVoxelGrid(cloud, d, repeats);
  }
#endif
#if RBFKNN_HAVE_CGAL
  else if (work == "cgal-grid")
  {
    timing = CgalGridSimplify(cloud, d, repeats);
  }
#endif
  else
  {
    std::fprintf(stderr, "unknown work %s\n", work.c_str());
    return EXIT_FAILURE;
  }
  std::printf("RESULT %.9g %lld %.3f %lld %.0f\n", timing.Seconds,
    static_cast<long long>(timing.Output), timing.PeakMiB,
    static_cast<long long>(cloud->GetNumberOfPoints()), timing.Candidates);
  return EXIT_SUCCESS;
}

/// Parent mode: run one case in a child process, stopped after `timeout` seconds
/// (0: never); a case that gives no result has Seconds < 0.
Timing Spawn(const std::string& self, const std::string& work, const std::string& spec, int threads,
  int repeats, int d, vtkIdType* points = nullptr, int timeout = 0)
{
  std::string command = (timeout > 0 ? "timeout " + std::to_string(timeout) + " " : "") + "'" +
    self + "' --case " + work + " --cloud '" + spec + "' --threads " + std::to_string(threads) +
    " --repeats " + std::to_string(repeats) + " --warmup " + std::to_string(WarmupRuns) +
    " --min-time " + std::to_string(MinimumSeconds) + " --grid " + std::to_string(d);
  Timing timing;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  char line[512];
  while (pipe && std::fgets(line, sizeof(line), pipe.get()))
  {
    long long output = 0, n = 0;
    if (std::sscanf(line, "RESULT %lf %lld %lf %lld %lf", &timing.Seconds, &output, &timing.PeakMiB,
          &n, &timing.Candidates) >= 4)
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

/// One case of a table row: a work on `threads` threads (on a grid of d for the
/// decimation).
struct Case
{
  std::string Work;
  int Threads;
  int Grid;
};

/**
 * The cases of one table row on one cloud, spawned in turn `rounds` times (A B C, A B C,
 * ...), so that a slow spell of the machine (this project's VM varies by +-20%) falls on
 * all of them rather than on one and the row's ratios hold still. A case's time is the
 * median of its rounds, each the median of `repeats` runs; `points` gets the cloud's size.
 */
std::vector<Timing> SpawnRounds(const std::string& self, const std::vector<Case>& cases,
  const std::string& spec, int repeats, int rounds, vtkIdType* points)
{
  std::vector<std::vector<Timing>> runs(cases.size());
  for (int round = 0; round < rounds; ++round)
  {
    for (size_t c = 0; c < cases.size(); ++c)
    {
      runs[c].push_back(Spawn(self, cases[c].Work, spec, cases[c].Threads, repeats, cases[c].Grid,
        c == 0 && round == 0 ? points : nullptr));
    }
  }
  std::vector<Timing> medians;
  for (std::vector<Timing>& timings : runs)
  {
    std::sort(timings.begin(), timings.end(),
      [](const Timing& a, const Timing& b) { return a.Seconds < b.Seconds; });
    medians.push_back(timings[timings.size() / 2]);
  }
  return medians;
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

/// "12.3 ms, 30.8 ns/pt" (or "skipped").
std::string TimeCell(const Timing& t, vtkIdType n)
{
  if (t.Seconds < 0)
  {
    return "skipped";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%s, %.1f ns/pt", Seconds(t.Seconds).c_str(),
    n > 0 ? t.Seconds * 1e9 / static_cast<double>(n) : 0.0);
  return text;
}

/// "34 MiB, 8.9 B/pt" (or "-").
std::string MemoryCell(const Timing& t, vtkIdType n)
{
  if (t.Seconds < 0)
  {
    return "-";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f MiB, %.1f B/pt", t.PeakMiB,
    n > 0 ? t.PeakMiB * 1048576.0 / static_cast<double>(n) : 0.0);
  return text;
}

using CloudList = std::vector<std::pair<std::string, std::string>>; // name, spec

/// The smoothing table: ours on 1 and `threads` threads against vtkPointSmoothingFilter
/// (on `threads`) and the bare k-NN pass (on 1 and on `threads`).
void PrintSmoothing(const std::string& self, const CloudList& clouds, int repeats, int rounds,
  int threads, bool full, bool oursOnly)
{
  std::printf("| cloud | points | work | RBFKNN, 1 thread | RBFKNN, %d threads | speed-up | "
              "k-NN floor, 1 thread | k-NN floor, %d threads | RBFKNN / floor (1; %d threads) | "
              "Tangent Plane, %d threads | Tangent Plane / floor | "
              "vtkPointSmoothingFilter, %d threads | RBFKNN peak memory | input |\n",
    threads, threads, threads, threads, threads);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& cloud : clouds)
  {
    vtkIdType n = 0;
    std::vector<Case> cases{ { "smooth", 1, 0 }, { "smooth", threads, 0 },
      { "smooth-tangent", threads, 0 } };
    if (!oursOnly)
    {
      cases.push_back({ "floor", 1, 0 });
      cases.push_back({ "floor", threads, 0 });
    }
    const std::vector<Timing> row = SpawnRounds(self, cases, cloud.second, repeats, rounds, &n);
    const Timing& ours1 = row[0];
    const Timing& oursN = row[1];
    const Timing& tangentN = row[2];
    const Timing floor1 = oursOnly ? Timing() : row[3];
    const Timing floorN = oursOnly ? Timing() : row[4];
    Timing theirs; // far slower: once, not in the rounds
    if (!oursOnly && (full || n <= 500000))
    {
      theirs = Spawn(self, "vtk-smooth", cloud.second, threads, repeats, 0);
    }
    std::printf("| %s | %lld | smooth k=25, 1 it. | %s | %s | %s | %s | %s | %s; %s | %s | %s | "
                "%s | %s | %.0f MiB |\n",
      cloud.first.c_str(), static_cast<long long>(n), TimeCell(ours1, n).c_str(),
      TimeCell(oursN, n).c_str(), Ratio(ours1.Seconds, oursN.Seconds).c_str(),
      TimeCell(floor1, n).c_str(), TimeCell(floorN, n).c_str(),
      Ratio(ours1.Seconds, floor1.Seconds).c_str(), Ratio(oursN.Seconds, floorN.Seconds).c_str(),
      TimeCell(tangentN, n).c_str(), Ratio(tangentN.Seconds, floorN.Seconds).c_str(),
      TimeCell(theirs, n).c_str(), MemoryCell(oursN, n).c_str(), 3.0 * 8.0 * n / 1048576.0);
    std::fflush(stdout);
  }
  std::printf("\nk-NN floor: nanoflann, k = 25 for every point, queries in the tree's leaf order, "
              "index build included. vtkPointSmoothingFilter: NeighborhoodSize 25, 1 iteration; "
              "skipped beyond 500,000 points unless --full.\n\n");
}

/// The faster of two timings (a skipped one, Seconds < 0, loses).
double Fastest(const Timing& a, const Timing& b)
{
  if (a.Seconds < 0 || b.Seconds < 0)
  {
    return std::max(a.Seconds, b.Seconds);
  }
  return std::min(a.Seconds, b.Seconds);
}

/// The decimation table: ours on 1 and `threads` threads against PCL's VoxelGrid and
/// CGAL's grid_simplify_point_set (1 thread each) and vtkVoxelGrid (on `threads`).
void PrintDecimation(const std::string& self, const CloudList& clouds, int repeats, int rounds,
  int threads, bool full, bool oursOnly)
{
  std::printf("| cloud | points | grid | RBFKNN out | RBFKNN, 1 thread | RBFKNN, %d threads | "
              "speed-up | PCL VoxelGrid, 1 thread (out) | CGAL grid_simplify, 1 thread (out) | "
              "RBFKNN 1 thread / fastest peer | RBFKNN %d threads / fastest peer | "
              "RBFKNN peak memory (%d threads) | PCL peak memory | CGAL peak memory | "
              "vtkVoxelGrid, %d threads |\n",
    threads, threads, threads, threads);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& cloud : clouds)
  {
    for (int d : { 50, 400, 1000 })
    {
      vtkIdType n = 0;
      std::vector<Case> cases{ { "decimate", 1, d }, { "decimate", threads, d } };
      if (!oursOnly)
      {
        cases.push_back({ "pcl-voxel", 1, d });
        cases.push_back({ "cgal-grid", 1, d });
      }
      const std::vector<Timing> row = SpawnRounds(self, cases, cloud.second, repeats, rounds, &n);
      const Timing& dec1 = row[0];
      const Timing& decN = row[1];
      const Timing pcl = oursOnly ? Timing() : row[2];
      const Timing cgal = oursOnly ? Timing() : row[3];
      Timing voxel; // far slower: once, not in the rounds
      if (!oursOnly && (full || static_cast<double>(d) * d * d <= 1e8))
      {
        voxel = Spawn(self, "vtk-voxel", cloud.second, threads, repeats, d);
      }
      const double peer = Fastest(pcl, cgal);
      std::printf(
        "| %s | %lld | %d^3 | %lld | %s | %s | %s | %s (%lld) | %s (%lld) | %s | %s | %s | "
        "%s | %s | %s |\n",
        cloud.first.c_str(), static_cast<long long>(n), d, static_cast<long long>(decN.Output),
        TimeCell(dec1, n).c_str(), TimeCell(decN, n).c_str(),
        Ratio(dec1.Seconds, decN.Seconds).c_str(), TimeCell(pcl, n).c_str(),
        static_cast<long long>(pcl.Output), TimeCell(cgal, n).c_str(),
        static_cast<long long>(cgal.Output), Ratio(dec1.Seconds, peer).c_str(),
        Ratio(decN.Seconds, peer).c_str(), MemoryCell(decN, n).c_str(), MemoryCell(pcl, n).c_str(),
        MemoryCell(cgal, n).c_str(), TimeCell(voxel, n).c_str());
      std::fflush(stdout);
    }
  }
  std::printf(
    "\nNot the same operation, compared as closely as the peers allow: RBFKNN gives, per grid "
    "node, the mean of the up to k = 25 points nearest to the node within r = |h| / 3 "
    "((d + 1)^3 nodes, h = box / d); PCL VoxelGrid the centroid of all the points of each "
    "occupied voxel (d^3 voxels of size box / d, input converted to float untimed); CGAL "
    "grid_simplify_point_set keeps one input point per occupied cube of side max(box) / d "
    "(input copied untimed before each run); vtkVoxelGrid (manual divisions d, skipped beyond "
    "1e8 bins unless --full) the mean per bin. A ratio is ours over the faster peer.\n");
}

/**
 * --adversarial: every adversarial cloud of each size against the noisy surface of
 * that size, for each of our works (see the file documentation).
 */
int RunAdversarial(const std::string& self, const std::vector<vtkIdType>& sizes, int repeats,
  int timeout, int threads)
{
  std::printf(
    "RBFKNN adversarial benchmark, %d thread(s) (vtkSMPTools STDThread), VTK %s; median "
    "of %d runs or more (adding up to %.1f s) after %d untimed (1 run when one takes over "
    "10 s), each case in its own "
    "process, stopped after %d s; peak memory = resident-set growth over the loaded "
    "cloud; ratios against the noisy surface of the same size\n\n",
    threads, vtkVersion::GetVTKVersion(), repeats, MinimumSeconds, WarmupRuns, timeout);
  std::printf("| cloud | points | work | time | vs surface | peak memory | vs surface | output | "
              "candidates / point |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const char* works[][2] = { { "smooth", "smooth k=25, distance" },
    { "smooth-tangent", "smooth k=25, tangent plane" }, { "decimate", "decimate 50^3, binning" },
    { "decimate-locator", "decimate 50^3, kd-tree" } };
  double worst[2] = { 0.0, 0.0 }; // time and memory ratios
  for (vtkIdType n : sizes)
  {
    const std::string count = std::to_string(n);
    std::vector<std::pair<std::string, std::string>> clouds{ { "surface", "surface:" + count } };
    for (int copies : { 2, 10, 100, 1000, 10000, 100000 })
    {
      if (copies < n)
      {
        clouds.emplace_back(
          std::to_string(copies) + " copies", "dup:" + count + ":" + std::to_string(copies));
      }
    }
    clouds.emplace_back("lattice 1e-3", "lattice:" + count + ":0.001");
    clouds.emplace_back("lattice 2e-2", "lattice:" + count + ":0.02");
    clouds.emplace_back("half in a 1e-4 ball", "halfball:" + count);
    clouds.emplace_back("1e-3 ball + 1 far", "farball:" + count);
    clouds.emplace_back("line", "line:" + count);
    clouds.emplace_back("plane", "plane:" + count);
    for (const auto& work : works)
    {
      Timing reference;
      for (const auto& cloud : clouds)
      {
        vtkIdType points = 0;
        const Timing t = Spawn(self, work[0], cloud.second, threads, repeats, 50, &points, timeout);
        if (&cloud == &clouds.front())
        {
          reference = t;
        }
        const bool done = t.Seconds >= 0;
        char memoryRatio[32] = "-";
        if (done && reference.Seconds >= 0 && reference.PeakMiB > 0)
        {
          std::snprintf(memoryRatio, sizeof(memoryRatio), "%.2fx", t.PeakMiB / reference.PeakMiB);
        }
        if (done && &cloud != &clouds.front())
        {
          worst[0] = std::max(worst[0], t.Seconds / reference.Seconds);
          worst[1] = std::max(worst[1], t.PeakMiB / std::max(reference.PeakMiB, 1e-9));
        }
        char candidates[32] = "-";
        if (done && t.Candidates >= 0 && points > 0)
        {
          std::snprintf(candidates, sizeof(candidates), "%.1f", t.Candidates / points);
        }
        std::printf("| %s | %lld | %s | %s | %s | %s | %s | %lld | %s |\n", cloud.first.c_str(),
          static_cast<long long>(n), work[1],
          done ? Seconds(t.Seconds).c_str() : ("> " + std::to_string(timeout) + " s").c_str(),
          done ? Ratio(t.Seconds, reference.Seconds).c_str() : "-", Memory(t).c_str(), memoryRatio,
          static_cast<long long>(t.Output), candidates);
        std::fflush(stdout);
      }
    }
  }
  std::printf("\nWorst ratio to the surface of the same size: time %.2fx, peak memory %.2fx "
              "(cases stopped by the timeout left out).\n",
    worst[0], worst[1]);
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<vtkIdType> sizes{ 40000, 400000, 4000000 };
  int repeats = 5;
  int rounds = 3;
  bool full = false;
  bool oursOnly = false; // for profiling: no VTK filters, no floor
  bool adversarial = false;
  bool sizesGiven = false, repeatsGiven = false;
  int timeout = 600;
  std::string only; // "smooth" or "decimate": that work alone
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
      sizesGiven = true;
    }
    else if (arg == "--repeats" && a + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++a]));
      repeatsGiven = true;
    }
    else if (arg == "--adversarial")
    {
      adversarial = true;
    }
    else if (arg == "--timeout" && a + 1 < argc)
    {
      timeout = std::max(0, std::atoi(argv[++a]));
    }
    else if (arg == "--min-time" && a + 1 < argc)
    {
      MinimumSeconds = std::max(0.0, std::atof(argv[++a]));
    }
    else if (arg == "--warmup" && a + 1 < argc)
    {
      WarmupRuns = std::max(0, std::atoi(argv[++a]));
    }
    else if (arg == "--rounds" && a + 1 < argc)
    {
      rounds = std::max(1, std::atoi(argv[++a]));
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
      std::printf("usage: %s [--sizes N,N,...] [--repeats R] [--rounds R] [--warmup W] "
                  "[--min-time S] [--full] "
                  "[--only smooth|decimate] [--ours-only] [file.ply ...]\n       %s --adversarial "
                  "[--sizes N,...] "
                  "[--repeats R] [--timeout seconds]\n",
        argv[0], argv[0]);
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
  if (adversarial)
  {
    return RunAdversarial(argv[0], sizesGiven ? sizes : std::vector<vtkIdType>{ 200000 },
      repeatsGiven ? repeats : 3, timeout, static_cast<int>(std::thread::hardware_concurrency()));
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
  std::printf(
    "RBFKNN benchmark on %s, vtkSMPTools STDThread, VTK %s; median of %d rounds, each "
    "the median of %d runs or more (adding up to %.1f s) after %d untimed (1 run when one "
    "takes over 10 s) in a process of its own, the "
    "cases of a row taking turns round by round; time per point in ns/pt; "
    "peak memory = the resident-set growth over the loaded cloud, per point in B/pt; "
    "every peer on 1 thread, RBFKNN on 1 and %d threads\n",
    cpu.c_str(), vtkVersion::GetVTKVersion(), rounds, repeats, MinimumSeconds, WarmupRuns, threads);
  std::printf("Peers (\"skipped\" when not built in or not run, never estimated): k-NN floor %s, "
              "PCL VoxelGrid %s, CGAL grid_simplify_point_set %s\n\n",
    RBFKNN_HAVE_NANOFLANN ? "nanoflann" : "not found",
#if RBFKNN_HAVE_PCL
    "PCL " PCL_VERSION_PRETTY,
#else
    "not found",
#endif
#if RBFKNN_HAVE_CGAL
    "CGAL " CGAL_STR(CGAL_VERSION)
#else
    "not found"
#endif
  );
  if (only.empty() || only == "smooth")
  {
    PrintSmoothing(self, clouds, repeats, rounds, threads, full, oursOnly);
  }
  if (only.empty() || only == "decimate")
  {
    PrintDecimation(self, clouds, repeats, rounds, threads, full, oursOnly);
  }
  return EXIT_SUCCESS;
}
