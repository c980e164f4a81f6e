// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * RBFKNN's denoising benchmark: the protocol of the learned point-cloud denoisers
 * (score-based denoising, Luo and Hu 2021; PD-Flow; IterativePFN), re-created with the
 * meshes given and our own noise draws, every method on the same draws.
 *
 *   RBFKNNDenoise [--sizes 10000,50000] [--noise 0.01,0.02,0.03] [--seed 1]
 *                 [--methods input,default,...] [--per-shape] [--threads T] mesh.obj|ply ...
 *
 * For each mesh (normalised to the unit sphere: its vertices' bounding-box centre at the
 * origin, the farthest vertex at distance 1), each size N and each noise level s:
 * - the clean sample: exactly N Poisson-disk points on the surface, by sample
 *   elimination (Yuksel 2015) from 6N points uniform by area;
 * - the noisy input: the clean sample plus Gaussian noise of standard deviation s on
 *   every coordinate, with a seed of its own per (mesh name, N, s);
 * - the metrics, both x 1e4: CD, the mean squared distance from the output points to the
 *   nearest clean point plus the mean squared distance from the clean points to the
 *   nearest output point; P2M, the mean squared distance from the output points to the
 *   mesh plus the mean over the mesh's triangles of the squared distance from the
 *   triangle to the nearest output point.
 * By default 3% is left out at 50,000 points, as the literature's table does; an
 * explicit --noise runs every level at every size.
 * Methods (--methods, short names): input (the noisy input itself), default
 * (vtkRBFKNNSmoothFilter with no parameter set), tp1, tp4, fp4 (TangentPlane, 1 and 4
 * iterations, 4 with FeaturePreserving), dist1 (Distance, 1 iteration), jet (CGAL
 * jet_smooth_point_set, k = 25), bilateral (CGAL bilateral_smooth_point_set, 4 passes,
 * k = 25, normals by jet_estimate_normals, k = 25), mls (PCL MovingLeastSquares, order 2,
 * radius the median distance to the 25th nearest neighbour; run by the helper program
 * RBFKNNDenoiseMLS, as Debian's PCL links a VTK of its own). A peer missing at configure
 * time is reported as skipped. The CGAL peers run on one thread (Sequential_tag), the
 * rest on --threads (default: every core).
 * It prints, for each N, the mean over the shapes of each method's metrics; the shapes
 * on which the default is worse than its input; the default's estimated noise over the
 * true one and its iterations, when its output has the field data RBFKNNEstimatedNoise
 * and RBFKNNIterations; each method's total wall time; with --per-shape, every row.
 * Progress, one line per run, goes to stderr.
 */
#include "RBFKNNDenoiseProtocol.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

#if RBFKNN_HAVE_CGAL
#include <CGAL/Simple_cartesian.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/property_map.h>
#include <CGAL/version_macros.h>
#endif
#if RBFKNN_HAVE_PCL
#include <pcl/pcl_config.h> // PCL_VERSION_PRETTY
#include <unistd.h>         // rmdir
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{
using namespace rbfknn::denoise;
using Clock = std::chrono::steady_clock;

/// What a method returns: its points and, from our filter, the field data it reports
/// (negative when absent).
struct Output
{
  Cloud Points;
  double EstimatedNoise = -1.0;
  double Iterations = -1.0;
  double Seconds = -1.0; // >= 0: the method's own time, when it ran in another process
};

vtkSmartPointer<vtkPolyData> ToPolyData(const Cloud& xyz)
{
  vtkNew<vtkDoubleArray> array;
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), array->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(array);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

/// The first value of the output's field array `name`, or -1.
double FieldValue(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : -1.0;
}

/// vtkRBFKNNSmoothFilter on the noisy cloud after `configure` sets its parameters.
Output RunRBFKNN(const Cloud& noisy, const std::function<void(vtkRBFKNNSmoothFilter*)>& configure)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetInputData(ToPolyData(noisy));
  configure(filter);
  filter->Update();
  vtkPolyData* result = filter->GetOutput();
  Output out;
  const vtkIdType n = result->GetNumberOfPoints();
  out.Points.resize(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    result->GetPoint(i, &out.Points[3 * i]);
  }
  out.EstimatedNoise = FieldValue(result, "RBFKNNEstimatedNoise");
  out.Iterations = FieldValue(result, "RBFKNNIterations");
  return out;
}

#if RBFKNN_HAVE_CGAL
using Kernel = CGAL::Simple_cartesian<double>;

/// CGAL's jet smoothing (k = 25, its default fitting and Monge degrees of 2).
Output CgalJet(const Cloud& noisy)
{
  std::vector<Kernel::Point_3> points;
  points.reserve(noisy.size() / 3);
  for (size_t i = 0; i < noisy.size(); i += 3)
  {
    points.emplace_back(noisy[i], noisy[i + 1], noisy[i + 2]);
  }
  CGAL::jet_smooth_point_set<CGAL::Sequential_tag>(points, 25);
  Output out;
  for (const auto& p : points)
  {
    out.Points.insert(out.Points.end(), { p.x(), p.y(), p.z() });
  }
  return out;
}

/// CGAL's bilateral smoothing, 4 passes of k = 25 (its default sharpness angle of 30
/// degrees), on the normals of jet_estimate_normals (k = 25), as CGAL's example does.
Output CgalBilateral(const Cloud& noisy)
{
  using PointNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<PointNormal> points;
  points.reserve(noisy.size() / 3);
  for (size_t i = 0; i < noisy.size(); i += 3)
  {
    points.emplace_back(Kernel::Point_3(noisy[i], noisy[i + 1], noisy[i + 2]), CGAL::NULL_VECTOR);
  }
  const auto maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointNormal>())
                      .normal_map(CGAL::Second_of_pair_property_map<PointNormal>());
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(points, 25, maps);
  for (int pass = 0; pass < 4; ++pass)
  {
    CGAL::bilateral_smooth_point_set<CGAL::Sequential_tag>(points, 25, maps);
  }
  Output out;
  for (const auto& p : points)
  {
    out.Points.insert(out.Points.end(), { p.first.x(), p.first.y(), p.first.z() });
  }
  return out;
}
#endif

/// The median over the points of the distance to their 25th nearest neighbour (the
/// point itself not counted): PCL's MLS radius.
double MedianNeighbourDistance(const Cloud& xyz)
{
  const Tree tree(xyz);
  const size_t n = xyz.size() / 3;
  std::vector<double> d(n);
  vtkSMPThreadLocal<std::vector<std::uint32_t>> ids;
  vtkSMPThreadLocal<std::vector<double>> d2;
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        d[i] = std::sqrt(tree.KthDistance2(&xyz[3 * i], 26, ids.Local(), d2.Local()));
      }
    });
  std::nth_element(d.begin(), d.begin() + n / 2, d.end());
  return d[n / 2];
}

#if RBFKNN_HAVE_PCL
/// The folder of the MLS helper's files, made on first use and removed at exit.
std::string ScratchFolder()
{
  static std::string folder;
  if (folder.empty())
  {
    char name[] = "/tmp/rbfknn-denoise-XXXXXX";
    if (!mkdtemp(name))
    {
      return folder;
    }
    folder = name;
    std::atexit(
      []()
      {
        std::remove((folder + "/in.bin").c_str());
        std::remove((folder + "/out.bin").c_str());
        rmdir(folder.c_str());
      });
  }
  return folder;
}

/// PCL's MovingLeastSquares (order 2, SIMPLE projection, no upsampling, every thread)
/// with the radius MedianNeighbourDistance gives, run by the RBFKNNDenoiseMLS program:
/// Debian's libpcl_surface links a VTK of its own. Its time is the radius's and the
/// helper's own, without the process start and the files. No points on failure.
Output PclMls(const Cloud& noisy)
{
  Output out;
  const auto start = Clock::now();
  const double radius = MedianNeighbourDistance(noisy);
  const double radiusSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  const std::string folder = ScratchFolder();
  const std::string in = folder + "/in.bin", result = folder + "/out.bin";
  std::FILE* file = folder.empty() ? nullptr : std::fopen(in.c_str(), "wb");
  const std::uint64_t n = noisy.size() / 3;
  const bool written = file && std::fwrite(&n, sizeof(n), 1, file) == 1 &&
    std::fwrite(noisy.data(), sizeof(double), noisy.size(), file) == noisy.size();
  if (!file || std::fclose(file) != 0 || !written)
  {
    std::fprintf(stderr, "RBFKNNDenoise: cannot write %s\n", in.c_str());
    return out;
  }
  char command[4096];
  std::snprintf(command, sizeof(command), "'%s' '%s' '%s' %.17g %d", RBFKNN_DENOISE_MLS, in.c_str(),
    result.c_str(), radius, vtkSMPTools::GetEstimatedNumberOfThreads());
  std::FILE* helper = popen(command, "r");
  double seconds = -1.0;
  const bool ran = helper && std::fscanf(helper, "%lf", &seconds) == 1;
  if (!helper || pclose(helper) != 0 || !ran)
  {
    std::fprintf(stderr, "RBFKNNDenoise: %s failed\n", RBFKNN_DENOISE_MLS);
    return out;
  }
  file = std::fopen(result.c_str(), "rb");
  std::uint64_t m = 0;
  if (file && std::fread(&m, sizeof(m), 1, file) == 1 && m <= n)
  {
    out.Points.resize(3 * m);
    if (std::fread(out.Points.data(), sizeof(double), 3 * m, file) != 3 * m)
    {
      out.Points.clear();
    }
  }
  if (file)
  {
    std::fclose(file);
  }
  out.Seconds = radiusSeconds + seconds;
  return out;
}
#endif

struct Method
{
  std::string Short, Label;
  std::function<Output(const Cloud&)> Run; // empty: not built (the peer was not found)
  double Seconds = 0.0;                    // total wall time
};

std::vector<Method> AllMethods()
{
  using Filter = vtkRBFKNNSmoothFilter;
  auto ours = [](std::function<void(Filter*)> configure)
  { return [configure](const Cloud& noisy) { return RunRBFKNN(noisy, configure); }; };
  std::vector<Method> methods = {
    { "input", "noisy input", [](const Cloud& noisy) { return Output{ noisy }; } },
    { "default", "RBFKNN default", ours([](Filter*) {}) },
    { "tp1", "RBFKNN TP 1 pass",
      ours(
        [](Filter* f)
        {
          f->SetMappingModeToTangentPlane();
          f->SetNumberOfIterations(1);
        }) },
    { "tp4", "RBFKNN TP 4 passes",
      ours(
        [](Filter* f)
        {
          f->SetMappingModeToTangentPlane();
          f->SetNumberOfIterations(4);
        }) },
    { "fp4", "RBFKNN TP+FP 4 passes",
      ours(
        [](Filter* f)
        {
          f->SetMappingModeToTangentPlane();
          f->SetNumberOfIterations(4);
          f->SetFeaturePreserving(true);
        }) },
    { "dist1", "RBFKNN Distance 1 pass",
      ours(
        [](Filter* f)
        {
          f->SetMappingModeToDistance();
          f->SetNumberOfIterations(1);
        }) },
    { "jet", "CGAL jet_smooth_point_set k=25", nullptr },
    { "bilateral", "CGAL bilateral_smooth_point_set 4 passes k=25", nullptr },
    { "mls", "PCL MovingLeastSquares order 2", nullptr },
  };
#if RBFKNN_HAVE_CGAL
  methods[6].Run = CgalJet;
  methods[7].Run = CgalBilateral;
#endif
#if RBFKNN_HAVE_PCL
  methods[8].Run = PclMls;
#endif
  return methods;
}

/// "a,b,c" split at the commas.
std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
  {
    parts.push_back(part);
  }
  return parts;
}

/// A number list; false when an entry is not a number or not above `low`.
bool ParseNumbers(const std::string& text, double low, std::vector<double>& values)
{
  values.clear();
  for (const std::string& part : Split(text))
  {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !(v > low) || !std::isfinite(v))
    {
      return false;
    }
    values.push_back(v);
  }
  return !values.empty();
}

struct Options
{
  std::vector<size_t> Sizes = { 10000, 50000 };
  std::vector<double> Noise = { 0.01, 0.02, 0.03 };
  bool NoiseGiven = false;
  std::uint64_t Seed = 1;
  std::vector<std::string> Methods; // short names; empty: all
  bool PerShape = false;
  int Threads = 0; // 0: vtkSMPTools' default (every core)
  std::vector<std::string> Meshes;

  /// The literature's table leaves 3% out at 50K; so do the defaults, not a --noise.
  bool Runs(size_t n, double s) const { return this->NoiseGiven || !(n >= 50000 && s > 0.025); }
};

const char* Usage = "usage: RBFKNNDenoise [--sizes 10000,50000] [--noise 0.01,0.02,0.03] "
                    "[--seed 1] [--methods input,default,tp1,tp4,fp4,dist1,jet,bilateral,mls] "
                    "[--per-shape] [--threads T] mesh.obj|mesh.ply ...\n";

/// The options, or a message in `error`.
Options Parse(int argc, char* argv[], std::string& error)
{
  Options o;
  for (int a = 1; a < argc && error.empty(); ++a)
  {
    const std::string arg = argv[a];
    const bool hasValue = a + 1 < argc;
    std::vector<double> values;
    if (arg == "--per-shape")
    {
      o.PerShape = true;
    }
    else if (arg == "--sizes" && hasValue)
    {
      if (!ParseNumbers(argv[++a], 0.0, values))
      {
        error = "--sizes needs positive whole numbers separated by commas";
      }
      o.Sizes.clear();
      for (double v : values)
      {
        o.Sizes.push_back(static_cast<size_t>(v));
        // The peers' neighbourhoods (k = 25) need a few times k points.
        error = v == std::floor(v) && v >= 100 && v < 1e8
          ? error
          : "--sizes: whole numbers from 100 to 1e8";
      }
    }
    else if (arg == "--noise" && hasValue)
    {
      o.NoiseGiven = true;
      if (!ParseNumbers(argv[++a], 0.0, o.Noise))
      {
        error = "--noise needs positive numbers separated by commas (0.01 = 1%)";
      }
    }
    else if (arg == "--seed" && hasValue)
    {
      char* end = nullptr;
      o.Seed = std::strtoull(argv[++a], &end, 10);
      error = *end == '\0' ? "" : "--seed needs a whole number";
    }
    else if (arg == "--threads" && hasValue)
    {
      char* end = nullptr;
      o.Threads = static_cast<int>(std::strtol(argv[++a], &end, 10));
      error = *end == '\0' && o.Threads >= 0 ? "" : "--threads needs a whole number >= 0";
    }
    else if (arg == "--methods" && hasValue)
    {
      o.Methods = Split(argv[++a]);
      error = o.Methods.empty() ? "--methods needs at least one name" : "";
    }
    else if (arg.compare(0, 2, "--") == 0)
    {
      error = "unknown option or missing value: " + arg;
    }
    else
    {
      o.Meshes.push_back(arg);
    }
  }
  if (error.empty() && o.Meshes.empty())
  {
    error = "no mesh given (the denoise target passes RBFKNN_BENCHMARK_MESHES)";
  }
  return o;
}

struct Result
{
  bool Done = false;
  Score S;
  double Seconds = 0.0;
  double EstimatedNoise = -1.0, Iterations = -1.0;
};

/// Every (shape, size, noise, method) result, and the selected methods.
struct Results
{
  const Options& O;
  std::vector<Method>& Methods;
  std::vector<size_t> Selected; // indices into Methods
  std::vector<std::string> Shapes;
  std::vector<Result> Cells;
  std::vector<Score> Clean; // the clean sample against itself, per (shape, size)

  Result& At(size_t shape, size_t size, size_t noise, size_t method)
  {
    const size_t index = ((shape * this->O.Sizes.size() + size) * this->O.Noise.size() + noise) *
        this->Methods.size() +
      method;
    return this->Cells.at(index);
  }
  /// The index of the method with this short name, or -1 when not selected.
  int Find(const std::string& name) const
  {
    for (size_t m : this->Selected)
    {
      if (this->Methods[m].Short == name)
      {
        return static_cast<int>(m);
      }
    }
    return -1;
  }
};

/// Runs every selected method on the draws of one shape, into `results`.
void RunShape(const Surface& surface, size_t shape, Results& results)
{
  const Options& o = results.O;
  const std::uint64_t name = NameHash(surface.Name);
  for (size_t si = 0; si < o.Sizes.size(); ++si)
  {
    const size_t n = o.Sizes[si];
    const Cloud clean = PoissonSample(surface, n, Mix(o.Seed ^ Mix(name ^ Mix(n))));
    const Tree cleanTree(clean);
    results.Clean.at(shape * o.Sizes.size() + si) = Evaluate(clean, clean, cleanTree, surface);
    for (size_t li = 0; li < o.Noise.size(); ++li)
    {
      const double s = o.Noise[li];
      if (!o.Runs(n, s))
      {
        continue;
      }
      const auto level = static_cast<std::uint64_t>(std::llround(s * 1e9));
      const Cloud noisy = AddNoise(clean, s, Mix(o.Seed ^ Mix(name ^ Mix(n ^ Mix(level)))));
      for (size_t m : results.Selected)
      {
        Method& method = results.Methods[m];
        const auto start = Clock::now();
        const Output out = method.Run(noisy);
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        const double seconds = out.Seconds >= 0 ? out.Seconds : wall;
        method.Seconds += seconds;
        Result& r = results.At(shape, si, li, m);
        r.Done = true;
        r.S = Evaluate(out.Points, clean, cleanTree, surface);
        r.Seconds = seconds;
        r.EstimatedNoise = out.EstimatedNoise;
        r.Iterations = out.Iterations;
        std::fprintf(stderr, "%s N=%zu s=%g %s: CD %.3f P2M %.3f (%.2f s)\n", surface.Name.c_str(),
          n, s, method.Short.c_str(), r.S.CD, r.S.P2M, seconds);
      }
    }
  }
}

std::string Percent(double s)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g%%", 100.0 * s);
  return text;
}

/// For each N, the mean over the shapes of each method's CD / P2M at each noise level.
void PrintMeans(Results& results)
{
  const Options& o = results.O;
  for (size_t si = 0; si < o.Sizes.size(); ++si)
  {
    std::printf("\n### N = %zu: mean over %zu shapes, CD / P2M (x 1e4, lower is better)\n\n",
      o.Sizes[si], results.Shapes.size());
    std::printf("| method |");
    std::string rule = "|---|";
    for (double s : o.Noise)
    {
      if (o.Runs(o.Sizes[si], s))
      {
        std::printf(" %s: CD / P2M |", Percent(s).c_str());
        rule += "---|";
      }
    }
    std::printf("\n%s\n", rule.c_str());
    for (size_t m : results.Selected)
    {
      std::printf("| %s |", results.Methods[m].Label.c_str());
      for (size_t li = 0; li < o.Noise.size(); ++li)
      {
        if (!o.Runs(o.Sizes[si], o.Noise[li]))
        {
          continue;
        }
        double cd = 0.0, p2m = 0.0;
        for (size_t shape = 0; shape < results.Shapes.size(); ++shape)
        {
          const Result& r = results.At(shape, si, li, m);
          cd += r.S.CD;
          p2m += r.S.P2M;
        }
        const double count = static_cast<double>(results.Shapes.size());
        std::printf(" %.2f / %.2f |", cd / count, p2m / count);
      }
      std::printf("\n");
    }
    double cd = 0.0, p2m = 0.0;
    for (size_t shape = 0; shape < results.Shapes.size(); ++shape)
    {
      cd += results.Clean[shape * o.Sizes.size() + si].CD;
      p2m += results.Clean[shape * o.Sizes.size() + si].P2M;
    }
    std::printf("\nThe clean sample itself (the floor): CD %.2f, P2M %.4f\n",
      cd / results.Shapes.size(), p2m / results.Shapes.size());
  }
}

/// For each (N, s), the shapes on which the default does worse than its own input.
void PrintWorse(Results& results)
{
  const int input = results.Find("input"), ours = results.Find("default");
  if (input < 0 || ours < 0)
  {
    if (ours >= 0)
    {
      std::printf("\n(Add the method input to see where the default is worse than its input.)\n");
    }
    return;
  }
  const Options& o = results.O;
  std::printf(
    "\nRBFKNN default worse than the noisy input (of %zu shapes):\n\n", results.Shapes.size());
  for (size_t si = 0; si < o.Sizes.size(); ++si)
  {
    for (size_t li = 0; li < o.Noise.size(); ++li)
    {
      if (!o.Runs(o.Sizes[si], o.Noise[li]))
      {
        continue;
      }
      std::string cdShapes, p2mShapes;
      int cd = 0, p2m = 0;
      for (size_t shape = 0; shape < results.Shapes.size(); ++shape)
      {
        const Score& a = results.At(shape, si, li, input).S;
        const Score& b = results.At(shape, si, li, ours).S;
        // NaN (an empty output) counts as worse.
        if (!(b.CD <= a.CD))
        {
          cdShapes += (cd++ ? ", " : "") + results.Shapes[shape];
        }
        if (!(b.P2M <= a.P2M))
        {
          p2mShapes += (p2m++ ? ", " : "") + results.Shapes[shape];
        }
      }
      std::printf("- N = %zu, %s: CD on %d%s%s%s; P2M on %d%s%s%s\n", o.Sizes[si],
        Percent(o.Noise[li]).c_str(), cd, cd ? " (" : "", cdShapes.c_str(), cd ? ")" : "", p2m,
        p2m ? " (" : "", p2mShapes.c_str(), p2m ? ")" : "");
    }
  }
}

/// The default's estimated noise over the true one and its iterations, when its output
/// reports them (field data RBFKNNEstimatedNoise and RBFKNNIterations).
void PrintEstimates(Results& results)
{
  const int ours = results.Find("default");
  if (ours < 0)
  {
    return;
  }
  const Options& o = results.O;
  bool header = false;
  for (size_t si = 0; si < o.Sizes.size(); ++si)
  {
    for (size_t li = 0; li < o.Noise.size(); ++li)
    {
      if (!o.Runs(o.Sizes[si], o.Noise[li]))
      {
        continue;
      }
      double sum = 0.0, lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
      double itLo = VTK_DOUBLE_MAX, itHi = -VTK_DOUBLE_MAX;
      size_t count = 0, within = 0; // within: the shapes estimated within 20%
      for (size_t shape = 0; shape < results.Shapes.size(); ++shape)
      {
        const Result& r = results.At(shape, si, li, ours);
        if (r.EstimatedNoise < 0 || r.Iterations < 0)
        {
          continue;
        }
        // The shapes are in unit-sphere units: the true noise in data units is s.
        const double ratio = r.EstimatedNoise / o.Noise[li];
        sum += ratio;
        lo = std::min(lo, ratio);
        hi = std::max(hi, ratio);
        itLo = std::min(itLo, r.Iterations);
        itHi = std::max(itHi, r.Iterations);
        within += std::fabs(ratio - 1.0) <= 0.2 ? 1 : 0;
        ++count;
      }
      if (count == 0)
      {
        continue;
      }
      if (!header)
      {
        std::printf("\nRBFKNN default: estimated noise / true noise, iterations made\n\n");
        std::printf("| N | noise | shapes | ratio mean | min | max | within 20%% | iterations |\n");
        std::printf("|---|---|---|---|---|---|---|---|\n");
        header = true;
      }
      std::printf("| %zu | %s | %zu | %.3f | %.3f | %.3f | %zu | %g-%g |\n", o.Sizes[si],
        Percent(o.Noise[li]).c_str(), count, sum / count, lo, hi, within, itLo, itHi);
    }
  }
}

void PrintPerShape(Results& results)
{
  const Options& o = results.O;
  std::printf("\nPer shape (x 1e4)\n\n| shape | N | noise | method | CD | P2M | time |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (size_t shape = 0; shape < results.Shapes.size(); ++shape)
  {
    for (size_t si = 0; si < o.Sizes.size(); ++si)
    {
      for (size_t li = 0; li < o.Noise.size(); ++li)
      {
        for (size_t m : results.Selected)
        {
          const Result& r = results.At(shape, si, li, m);
          if (r.Done)
          {
            std::printf("| %s | %zu | %s | %s | %.3f | %.3f | %.2f s |\n",
              results.Shapes[shape].c_str(), o.Sizes[si], Percent(o.Noise[li]).c_str(),
              results.Methods[m].Label.c_str(), r.S.CD, r.S.P2M, r.Seconds);
          }
        }
      }
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::string error;
  const Options o = Parse(argc, argv, error);
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))
  {
    std::printf("%s", Usage);
    return EXIT_SUCCESS;
  }
  if (!error.empty())
  {
    std::fprintf(stderr, "RBFKNNDenoise: %s\n%s", error.c_str(), Usage);
    return EXIT_FAILURE;
  }
  std::vector<Method> methods = AllMethods();
  Results results{ o, methods, {}, {},
    std::vector<Result>(o.Meshes.size() * o.Sizes.size() * o.Noise.size() * methods.size()),
    std::vector<Score>(o.Meshes.size() * o.Sizes.size()) };
  std::string skipped;
  for (size_t m = 0; m < methods.size(); ++m)
  {
    const bool wanted = o.Methods.empty() ||
      std::find(o.Methods.begin(), o.Methods.end(), methods[m].Short) != o.Methods.end();
    if (wanted && methods[m].Run)
    {
      results.Selected.push_back(m);
    }
    else if (wanted)
    {
      skipped += (skipped.empty() ? "" : ", ") + methods[m].Label;
    }
  }
  for (const std::string& name : o.Methods)
  {
    if (std::none_of(
          methods.begin(), methods.end(), [&](const Method& m) { return m.Short == name; }))
    {
      std::fprintf(stderr, "RBFKNNDenoise: unknown method '%s'\n%s", name.c_str(), Usage);
      return EXIT_FAILURE;
    }
  }
  if (results.Selected.empty())
  {
    std::fprintf(
      stderr, "RBFKNNDenoise: none of the methods asked for is built (%s)\n", skipped.c_str());
    return EXIT_FAILURE;
  }
  // The build's default backend may be Sequential; STDThread is in every build.
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(
    o.Threads > 0 ? o.Threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::printf("RBFKNN denoising benchmark: VTK %s, %d threads (%s), seed %llu; peers: %s, %s\n",
    vtkVersion::GetVTKVersion(), vtkSMPTools::GetEstimatedNumberOfThreads(),
    vtkSMPTools::GetBackend(), static_cast<unsigned long long>(o.Seed),
#if RBFKNN_HAVE_CGAL
    "CGAL " CGAL_STR(CGAL_VERSION) " (sequential)",
#else
    "CGAL not found",
#endif
#if RBFKNN_HAVE_PCL
    "PCL " PCL_VERSION_PRETTY);
#else
    "PCL not found");
#endif
  if (!skipped.empty())
  {
    std::printf("Skipped (not found at configure time): %s\n", skipped.c_str());
  }
  for (const std::string& path : o.Meshes)
  {
    const Surface surface = LoadSurface(path);
    if (surface.Size() == 0)
    {
      std::printf("Skipped %s: unreadable, not OBJ or PLY, or without triangles\n", path.c_str());
      continue;
    }
    results.Shapes.push_back(surface.Name);
    RunShape(surface, results.Shapes.size() - 1, results);
  }
  if (results.Shapes.empty())
  {
    std::fprintf(stderr, "RBFKNNDenoise: no usable mesh\n");
    return EXIT_FAILURE;
  }
  PrintMeans(results);
  PrintWorse(results);
  PrintEstimates(results);
  std::printf("\nTotal wall time per method (the methods' own runs, metrics not included)\n\n");
  std::printf("| method | seconds |\n|---|---|\n");
  for (size_t m : results.Selected)
  {
    std::printf("| %s | %.1f |\n", methods[m].Label.c_str(), methods[m].Seconds);
  }
  if (o.PerShape)
  {
    PrintPerShape(results);
  }
  return EXIT_SUCCESS;
}
