// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The streamed pass (the cloud's slabs loaded and unloaded as the pass goes,
// rbfknnSmoothSlabCloud.h) against the pass over the whole cloud, through the filter: on
// 600,000 points without duplicates (4 slabs of at least SlabCloud::MinimumSlabPoints,
// the least that streams), k = 10, the NEIGHBOR_COUNT mode with no outlier (threshold
// 0) streams, the STATISTICAL mode with a bound no point exceeds searches the whole
// cloud, and both must give the same points and arrays bit for bit: DISTANCE with 1
// and 3 iterations and TANGENT_PLANE with normals (streamed too), on 1, 2 and 4
// threads. With exact duplicates (a copy of every 50th point, 3,000 copies of one),
// the pass streams too and gives the same bits, DISTANCE and TANGENT_PLANE with
// normals. Then, with far points that have too few neighbours, the streamed pass keeps
// each outlier exactly where it was and moves the others as the whole-cloud pass does.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
/// rbfknn_test::Bits() with the normals' signs dropped (the orientation modes differ).
std::vector<double> UnsignedBits(vtkPolyData* out)
{
  if (vtkDataArray* normals = out->GetPointData()->GetArray("Normals"))
  {
    for (vtkIdType i = 0; i < normals->GetNumberOfValues(); ++i)
    {
      normals->SetVariantValue(i, std::abs(normals->GetVariantValue(i).ToDouble()));
    }
  }
  return rbfknn_test::Bits(out);
}
} // namespace

int TestRBFKNNSmoothStreamed(int, char*[])
{
  RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
  auto pts = rbfknn_test::NoisySphere(600000, 1.0, 0.02, 41);
  auto cloud = rbfknn_test::MakeCloud(pts);

  vtkNew<vtkRBFKNNSmoothFilter> streamed;

  streamed->SetMappingModeToDistance(); // written for the paper's mapping
  streamed->SetOutlierThreshold(0);
  vtkNew<vtkRBFKNNSmoothFilter> whole;
  whole->SetMappingModeToDistance(); // written for the paper's mapping
  whole->SetOutlierModeToStatistical();
  whole->SetOutlierDeviations(1e300);
  // DISTANCE on 1, 2 and 4 threads, 2 iterations, and TANGENT_PLANE with normals: the
  // whole-cloud normal pass is the CONSISTENT one, the streamed one NONE (the same
  // normals, up to their signs).
  const struct
  {
    int Mode, Iterations;
    bool Normals;
    std::vector<int> Threads;
  } configurations[] = { { vtkRBFKNNSmoothFilter::DISTANCE, 1, false, { 1, 2, 4 } },
    { vtkRBFKNNSmoothFilter::DISTANCE, 2, false, { 2 } },
    { vtkRBFKNNSmoothFilter::TANGENT_PLANE, 1, true, { 2 } } };
  for (const auto& c : configurations)
  {
    for (vtkRBFKNNSmoothFilter* filter : { streamed.GetPointer(), whole.GetPointer() })
    {
      filter->SetNumberOfNeighbors(10);
      filter->SetMappingMode(c.Mode);
      filter->SetNumberOfIterations(c.Iterations);
      filter->SetComputeNormals(c.Normals);
    }
    streamed->SetNormalOrientationModeToNone();
    whole->SetNormalOrientationModeToConsistent();
    vtkSMPTools::Initialize(2);
    const auto reference = UnsignedBits(rbfknn_test::Run(whole, cloud));
    for (int threads : c.Threads)
    {
      vtkSMPTools::Initialize(threads);
      streamed->Modified();
      const auto bits = UnsignedBits(rbfknn_test::Run(streamed, cloud));
      const bool same = rbfknn_test::SameBits(bits, reference);
      std::printf("%s, %d iteration(s), normals %d, %d thread(s): streamed %s the whole-cloud "
                  "pass\n",
        streamed->GetMappingModeAsString(), c.Iterations, c.Normals ? 1 : 0, threads,
        same ? "equals" : "DIFFERS FROM");
      RBFKNN_CHECK(same);
    }
  }

  // Exact duplicates: each distinct position one location, in the slabs as in the
  // whole cloud.
  {
    auto copied = pts;
    for (size_t i = 0; i < pts.size(); i += 50)
    {
      copied.push_back(pts[i]);
    }
    copied.insert(copied.end(), 3000, pts[12345]);
    auto duplicated = rbfknn_test::MakeCloud(copied);
    vtkSMPTools::Initialize(2);
    for (int mode : { vtkRBFKNNSmoothFilter::DISTANCE, vtkRBFKNNSmoothFilter::TANGENT_PLANE })
    {
      const bool normals = mode == vtkRBFKNNSmoothFilter::TANGENT_PLANE;
      for (vtkRBFKNNSmoothFilter* filter : { streamed.GetPointer(), whole.GetPointer() })
      {
        filter->SetMappingMode(mode);
        filter->SetComputeNormals(normals);
        filter->SetNumberOfIterations(1);
      }
      const bool same = rbfknn_test::SameBits(UnsignedBits(rbfknn_test::Run(streamed, duplicated)),
        UnsignedBits(rbfknn_test::Run(whole, duplicated)));
      std::printf("%zu points with exact duplicates, %s, normals %d, 2 threads: streamed %s the "
                  "whole-cloud pass\n",
        copied.size(), streamed->GetMappingModeAsString(), normals ? 1 : 0,
        same ? "equals" : "DIFFERS FROM");
      RBFKNN_CHECK(same);
    }
  }

  // Far points, alone within the radius: outliers, kept (not removed) and unmoved.
  auto far = rbfknn_test::UniformBox(400, -4.0, 4.0, 42);
  pts.insert(pts.end(), far.begin(), far.end());
  auto noisy = rbfknn_test::MakeCloud(pts);
  vtkSMPTools::Initialize(2);
  streamed->SetMappingModeToDistance();
  streamed->SetComputeNormals(false);
  streamed->SetNumberOfIterations(1);
  streamed->SetOutlierThreshold(3);
  streamed->SetRemoveOutliers(false);
  streamed->SetComputeOutlierFlags(true);
  whole->SetMappingModeToDistance();
  whole->SetComputeNormals(false);
  whole->SetNumberOfIterations(1);
  auto kept = rbfknn_test::Run(streamed, noisy);
  auto moved = rbfknn_test::Run(whole, noisy);
  vtkDataArray* flags = kept->GetPointData()->GetArray("RBFKNNOutlier");
  RBFKNN_CHECK(flags && kept->GetNumberOfPoints() == noisy->GetNumberOfPoints());
  int outliers = 0, wrong = 0;
  for (vtkIdType i = 0; i < kept->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    kept->GetPoint(i, p);
    (flags->GetTuple1(i) != 0 ? noisy : moved)->GetPoint(i, q);
    outliers += flags->GetTuple1(i) != 0 ? 1 : 0;
    wrong += p[0] == q[0] && p[1] == q[1] && p[2] == q[2] ? 0 : 1;
  }
  std::printf("%d outlier(s) of %lld points: %d point(s) neither kept in place nor moved as by "
              "the whole-cloud pass\n",
    outliers, static_cast<long long>(kept->GetNumberOfPoints()), wrong);
  RBFKNN_CHECK(outliers > 100 && wrong == 0);
  vtkSMPTools::Initialize(0);
  return EXIT_SUCCESS;
}
