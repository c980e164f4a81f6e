// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Separate filter instances executing at once on 2 and 4 application threads, each on a
// cloud of its own: the smoothing in Distance mode, in Tangent Plane mode with
// FeaturePreserving and CONSISTENT normals, chained into a decimation, and the
// decimation with both search strategies. Every output equals the same filter run
// alone, bit for bit; progress comes only from the thread that called Update(). The
// first round starts on the Sequential backend, as Debian's VTK does, so that the
// ALL_CORES switch happens while other executions start. One of the four threads uses
// AS_CONFIGURED. Arguments: [rounds] [points per thread] (default 3 and 12,000).
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace
{
constexpr int Configurations = 4;

/// Counts the progress events of one execution and those fired from another thread.
struct ProgressCheck
{
  std::thread::id Caller;
  int Events = 0;
  int Foreign = 0;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* check = static_cast<ProgressCheck*>(clientData);
  ++check->Events;
  if (std::this_thread::get_id() != check->Caller)
  {
    ++check->Foreign;
  }
}

/// Run configuration `c` on `cloud` with new filter instances; the bits of its output.
std::vector<double> RunConfiguration(int c, vtkPolyData* cloud, bool asConfigured, int& foreign)
{
  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetMappingModeToDistance(); // written for the paper's mapping
  vtkNew<vtkGridDecimatePoints> decimate;
  ProgressCheck check{ std::this_thread::get_id() };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(&OnProgress);
  progress->SetClientData(&check);
  smooth->AddObserver(vtkCommand::ProgressEvent, progress);
  decimate->AddObserver(vtkCommand::ProgressEvent, progress);
  if (asConfigured)
  {
    smooth->SetThreadingPolicyToAsConfigured();
    decimate->SetThreadingPolicyToAsConfigured();
  }
  decimate->SetGridResolution(30, 30, 30);
  vtkSmartPointer<vtkPolyData> out;
  switch (c)
  {
    case 0: // the paper's mapping
      smooth->SetMappingMode(vtkRBFKNNSmoothFilter::DISTANCE);
      smooth->SetNumberOfIterations(2);
      out = rbfknn_test::Run(smooth, cloud);
      break;
    case 1: // the tangent plane with every option that reads neighbours' neighbours
      smooth->SetMappingMode(vtkRBFKNNSmoothFilter::TANGENT_PLANE);
      smooth->SetNumberOfIterations(2);
      smooth->SetFeaturePreserving(true);
      smooth->SetComputeNormals(true);
      smooth->SetNormalOrientationModeToConsistent();
      smooth->SetOutlierMode(vtkRBFKNNSmoothFilter::STATISTICAL);
      out = rbfknn_test::Run(smooth, cloud);
      break;
    case 2: // smoothing chained into a decimation, as the service did
      smooth->SetMappingMode(vtkRBFKNNSmoothFilter::TANGENT_PLANE);
      smooth->SetComputeNormals(true);
      smooth->SetInputData(cloud);
      decimate->SetInputConnection(smooth->GetOutputPort());
      decimate->Update();
      out = vtkSmartPointer<vtkPolyData>::New();
      out->ShallowCopy(decimate->GetOutput());
      break;
    default: // the decimation's other strategy
      decimate->SetSearchStrategyToLocator();
      out = rbfknn_test::Run(decimate, cloud);
      break;
  }
  foreign += check.Foreign;
  return rbfknn_test::Bits(out);
}

vtkSmartPointer<vtkPolyData> ThreadCloud(int t, int points)
{
  auto pts = rbfknn_test::NoisySphere(points + 1700 * t, 1.0 + 0.1 * t, 0.01, 100 + t);
  auto halo = rbfknn_test::UniformBox(40, -3.0, 3.0, 200 + t); // outliers
  pts.insert(pts.end(), halo.begin(), halo.end());
  auto cloud = rbfknn_test::MakeCloud(pts);
  rbfknn_test::AddAttributeArrays(cloud);
  return cloud;
}

/// Run every configuration on `threads` application threads at once, `rounds` times,
/// each thread on clouds[t]: into results[t][c] the first round's bits, left empty where
/// a later round's differ.
void RunConcurrently(int threads, int rounds,
  const std::vector<vtkSmartPointer<vtkPolyData>>& clouds,
  std::vector<std::vector<std::vector<double>>>& results, std::atomic<int>& foreign)
{
  std::vector<std::vector<std::vector<double>>> got(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back(
      [&, t]()
      {
        int seen = 0;
        for (int r = 0; r < rounds; ++r)
        {
          for (int k = 0; k < Configurations; ++k)
          {
            const int c = (k + t + r) % Configurations; // threads in different stages
            auto bits = RunConfiguration(c, clouds[t], t == 3, seen);
            if (r == 0)
            {
              got[t].resize(Configurations);
              got[t][c] = std::move(bits);
            }
            else if (!rbfknn_test::SameBits(bits, got[t][c]))
            {
              got[t][c].clear(); // a round disagrees with the first: fail below
            }
          }
        }
        foreign += seen;
      });
  }
  for (std::thread& thread : pool)
  {
    thread.join();
  }
  results = std::move(got);
}
} // namespace

int TestRBFKNNConcurrency(int argc, char* argv[])
{
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int points = argc > 2 ? std::max(1000, std::atoi(argv[2])) : 12000;
  std::vector<vtkSmartPointer<vtkPolyData>> clouds;
  for (int t = 0; t < 4; ++t)
  {
    clouds.push_back(ThreadCloud(t, points));
  }
  // Debian's default: no backend chosen. The first executions, on two threads at
  // once, make the switch.
  vtkSMPTools::SetBackend("Sequential");
  std::atomic<int> foreign{ 0 };
  std::vector<std::vector<std::vector<double>>> first;
  RunConcurrently(2, 1, clouds, first, foreign);
  std::printf("backend after the first executions: %s, %d thread(s)\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());

  // The single runs, one at a time.
  std::vector<std::vector<std::vector<double>>> alone(
    4, std::vector<std::vector<double>>(Configurations));
  int ignored = 0;
  for (int t = 0; t < 4; ++t)
  {
    for (int c = 0; c < Configurations; ++c)
    {
      alone[t][c] = RunConfiguration(c, clouds[t], t == 3, ignored);
      RBFKNN_CHECK(!alone[t][c].empty());
    }
  }
  int failures = 0;
  auto compare =
    [&](const char* label, int threads, const std::vector<std::vector<std::vector<double>>>& got)
  {
    for (int t = 0; t < threads; ++t)
    {
      for (int c = 0; c < Configurations; ++c)
      {
        if (!rbfknn_test::SameBits(got[t][c], alone[t][c]))
        {
          std::printf(
            "FAILED: %s, thread %d, configuration %d: not the single run's bits\n", label, t, c);
          ++failures;
        }
      }
    }
  };
  compare("first round (backend switch)", 2, first);
  for (int threads : { 2, 4 })
  {
    std::vector<std::vector<std::vector<double>>> got;
    RunConcurrently(threads, rounds, clouds, got, foreign);
    compare(threads == 2 ? "2 threads" : "4 threads", threads, got);
    std::printf("%d application threads, %d rounds of %d configurations: done\n", threads, rounds,
      Configurations);
  }
  std::printf("progress events fired from another thread than the caller's: %d\n", foreign.load());
  RBFKNN_CHECK(foreign == 0);
  RBFKNN_CHECK(failures == 0);
  return EXIT_SUCCESS;
}
