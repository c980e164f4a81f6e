// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Bit-identical output for 1, 2 and 4 threads (in the default modes, with
// TANGENT_PLANE + STATISTICAL, and with every new array: CONSISTENT normals,
// curvature, displacement, outlier flags) and for the automatic backend switch;
// the switch itself: a parallel backend only where Sequential was not chosen, all
// cores or VTK_SMP_MAX_THREADS of them, left switched, the threads a budget of the
// execution; the ThreadingPolicy: ALL_CORES switches even an explicit Sequential,
// AS_CONFIGURED keeps it, both keep an explicit parallel backend and thread count
// (GetNumberOfThreadsUsed).
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnSysThreads.h"
#include "rbfknnTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace
{
int ExpectedThreads()
{
  const char* env = std::getenv("VTK_SMP_MAX_THREADS");
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return env ? std::min(std::atoi(env), cores) : cores;
}
} // namespace

int TestRBFKNNSmoothThreads(int, char*[])
{
  // 40,000 points: 2 and 4 threads split the locator in two pieces
  // (SearchCloud::MinimumPiece), 1 thread keeps one.
  auto pts = rbfknn_test::NoisySphere(40000, 1.0, 0.02, 31);
  auto halo = rbfknn_test::UniformBox(300, -3.0, 3.0, 32); // outliers, removed
  pts.insert(pts.end(), halo.begin(), halo.end());
  auto cloud = rbfknn_test::MakeCloud(pts);
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfIterations(2);

  const bool haveSTDThread = vtkSMPTools::SetBackend("STDThread");
  RBFKNN_CHECK(haveSTDThread);
  // The normals with the CONSISTENT orientation and the diagnostics (outliers kept),
  // the tangent plane with the statistical outlier test (whose mean and deviation must
  // not depend on how the points were split among threads), then the paper's modes.
  std::vector<double> reference;
  for (int config : { 2, 1, 0 })
  {
    const bool options = config > 0;
    filter->SetMappingMode(
      options ? vtkRBFKNNSmoothFilter::TANGENT_PLANE : vtkRBFKNNSmoothFilter::DISTANCE);
    filter->SetOutlierMode(
      config == 1 ? vtkRBFKNNSmoothFilter::STATISTICAL : vtkRBFKNNSmoothFilter::NEIGHBOR_COUNT);
    filter->SetComputeNormals(config == 2);
    filter->SetNormalOrientationModeToConsistent();
    filter->SetComputeDisplacement(config == 2);
    filter->SetComputeOutlierFlags(config == 2);
    filter->SetRemoveOutliers(config != 2);
    reference.clear();
    for (int threads : { 1, 2, 4 })
    {
      vtkSMPTools::Initialize(threads);
      RBFKNN_CHECK(rbfknn::detail::ParallelBackendToUse() == nullptr); // chosen: kept
      filter->Modified();
      const auto bits = rbfknn_test::Bits(rbfknn_test::Run(filter, cloud));
      std::printf("STDThread, %d thread(s), %s mapping, %s outliers, normals %d: %zu values\n",
        threads, filter->GetMappingModeAsString(), filter->GetOutlierModeAsString(),
        filter->GetComputeNormals() ? 1 : 0, bits.size());
      if (reference.empty())
      {
        reference = bits;
      }
      RBFKNN_CHECK(bits.size() == reference.size());
      RBFKNN_CHECK(std::memcmp(bits.data(), reference.data(), bits.size() * sizeof(double)) == 0);
    }
  }

  // An ALL_CORES execution that finds another running on Sequential neither switches nor
  // waits (waiting could deadlock with the other's observers): it runs on one thread.
  vtkSMPTools::SetBackend("Sequential");
  {
    const rbfknn::detail::ExecutionScope running(false, 0); // AS_CONFIGURED, on Sequential
    int budget = 0;
    std::string during;
    std::thread other(
      [&]()
      {
        const rbfknn::detail::ExecutionScope scope(true, 0);
        budget = scope.Threads();
        during = vtkSMPTools::GetBackend();
      });
    other.join();
    std::printf("ALL_CORES beside a running execution on Sequential: %s, %d thread(s)\n",
      during.c_str(), budget);
    RBFKNN_CHECK(during == "Sequential" && budget == 1);
  }

  // Sequential, as Debian's VTK defaults to: an ALL_CORES execution switches the process
  // to a parallel backend and leaves it switched (switching back at its end would break
  // the loops of an execution on another thread); its threads are a budget of its own.
  vtkSMPTools::SetBackend("Sequential");
  vtkSMPTools::Initialize(0);
  const char* chosen = rbfknn::detail::ParallelBackendToUse();
  RBFKNN_CHECK(chosen != nullptr);
  std::string inside;
  int threadsInside = 0;
  {
    const rbfknn::detail::ExecutionScope scope(true, 0);
    inside = vtkSMPTools::GetBackend();
    threadsInside = scope.Threads();
    RBFKNN_CHECK(rbfknn::detail::ThreadBudget() == threadsInside);
    RBFKNN_CHECK(rbfknn::detail::Threads() == threadsInside);
    {
      const rbfknn::detail::ExecutionScope limited(true, 1); // nested, a share of one
      RBFKNN_CHECK(limited.Threads() == 1 && rbfknn::detail::Threads() == 1);
    }
    RBFKNN_CHECK(rbfknn::detail::Threads() == threadsInside);
  }
  std::printf("Sequential active: ran on %s with %d thread(s), expected %d\n", inside.c_str(),
    threadsInside, ExpectedThreads());
  RBFKNN_CHECK(inside == chosen);
  RBFKNN_CHECK(threadsInside == ExpectedThreads());
  RBFKNN_CHECK(inside == vtkSMPTools::GetBackend()); // left switched
  RBFKNN_CHECK(rbfknn::detail::ThreadBudget() == 0);
  RBFKNN_CHECK(rbfknn::detail::ParallelBackendToUse() == nullptr);
  filter->Modified();
  const auto bits = rbfknn_test::Bits(rbfknn_test::Run(filter, cloud));
  RBFKNN_CHECK(std::memcmp(bits.data(), reference.data(), bits.size() * sizeof(double)) == 0);

  // The ThreadingPolicy. ALL_CORES (the default) runs on a parallel backend where the
  // active one is Sequential, an explicit SetBackend("Sequential") included (vtkSMPTools
  // cannot tell it from VTK's default): the run above. AS_CONFIGURED leaves vtkSMPTools
  // as it is. Same bits either way.
  RBFKNN_CHECK(filter->GetThreadingPolicy() == vtkRBFKNNSmoothFilter::ALL_CORES);
  RBFKNN_CHECK(std::strcmp(filter->GetThreadingPolicyAsString(), "AllCores") == 0);
  std::string seen; // the backend active while the filter reports progress
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&seen);
  progress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      // The executive reports 0 and 1 outside the filter's work; the filter reports
      // the values between from inside it.
      const double value = *static_cast<double*>(callData);
      if (value > 0.0 && value < 1.0)
      {
        *static_cast<std::string*>(clientData) = vtkSMPTools::GetBackend();
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  auto runAs = [&](const char* label, const std::string& backend, int threads)
  {
    seen.clear();
    filter->Modified();
    const auto policyBits = rbfknn_test::Bits(rbfknn_test::Run(filter, cloud));
    std::printf("%s, %s active: ran on %s with %d thread(s), expected %s with %d\n", label,
      vtkSMPTools::GetBackend(), seen.c_str(), filter->GetNumberOfThreadsUsed(), backend.c_str(),
      threads);
    RBFKNN_CHECK(seen == backend);
    RBFKNN_CHECK(filter->GetNumberOfThreadsUsed() == threads);
    RBFKNN_CHECK(policyBits.size() == reference.size());
    RBFKNN_CHECK(
      std::memcmp(policyBits.data(), reference.data(), policyBits.size() * sizeof(double)) == 0);
    return EXIT_SUCCESS;
  };
  // One thread (VTK_SMP_MAX_THREADS=1 or a one-core machine) runs its loops on the
  // calling thread, on the same backend.
  vtkSMPTools::SetBackend("Sequential");
  RBFKNN_CHECK(runAs("AllCores", chosen, ExpectedThreads()) == EXIT_SUCCESS);
  vtkSMPTools::SetBackend("Sequential");
  filter->SetThreadingPolicyToAsConfigured();
  RBFKNN_CHECK(std::strcmp(filter->GetThreadingPolicyAsString(), "AsConfigured") == 0);
  RBFKNN_CHECK(runAs("AsConfigured", "Sequential", 1) == EXIT_SUCCESS);
  // An explicit parallel backend and thread count: kept by both policies.
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(2);
  const int configured = vtkSMPTools::GetEstimatedNumberOfThreads();
  RBFKNN_CHECK(runAs("AsConfigured", "STDThread", configured) == EXIT_SUCCESS);
  filter->SetThreadingPolicyToAllCores();
  RBFKNN_CHECK(runAs("AllCores", "STDThread", configured) == EXIT_SUCCESS);
  filter->SetThreadingPolicy(7); // clamped
  RBFKNN_CHECK(filter->GetThreadingPolicy() == vtkRBFKNNSmoothFilter::AS_CONFIGURED);
  filter->RemoveObserver(progress);
  vtkSMPTools::SetBackend("Sequential");
  vtkSMPTools::Initialize(0);

  // A backend named in the environment is the user's choice, Sequential included.
  setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 1);
  RBFKNN_CHECK(rbfknn::detail::ParallelBackendToUse() == nullptr);
  unsetenv("VTK_SMP_BACKEND_IN_USE");
  return EXIT_SUCCESS;
}
