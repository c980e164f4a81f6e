// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a small float cloud and parameters -> both filters.
 *
 * Layout (missing bytes read as 0): [0] number of points (0-95), [1] k (1-64),
 * [2] KernelSize (1-9), [3] iterations (0-3), [4] flags (bit 0: keep outliers, bit 1:
 * fixed smoothing radius, bit 2: fixed decimation radius, bit 3: density radius, bits
 * 4-5: precision, bit 6: TangentPlane mapping, bit 7: Statistical outliers), [5-7] grid resolution
 * (1-40 each), [8] MinimumSupport (1-8), [9] OutlierThreshold (0-7), [10-17] two float radii, then
 * 3 floats a point. Random bytes make NaN, Inf, 1e38, denormals and exact duplicates.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzz; the same source with
 * RBFKNNFuzzReplay.cxx's main() builds RBFKNNFuzzReplay, which the ordinary test suite runs
 * on the committed corpus and regressions (every crash found becomes a file there).
 * A crash, a sanitizer report, or a NaN in an output is a finding.
 */
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
struct Reader
{
  const uint8_t* Data;
  size_t Size;
  size_t At = 0;
  uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  float Float()
  {
    uint8_t bytes[4] = { this->Byte(), this->Byte(), this->Byte(), this->Byte() };
    float value;
    std::memcpy(&value, bytes, sizeof(value));
    return value;
  }
};

void CheckFinite(vtkPolyData* output, const char* filter)
{
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    output->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::fprintf(
        stderr, "%s emitted a non-finite point %lld\n", filter, static_cast<long long>(i));
      std::abort();
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  Reader in{ data, size };
  const int n = in.Byte() % 96;
  const int k = 1 + in.Byte() % 64;
  const int kernel = 1 + in.Byte() % 9;
  const int iterations = in.Byte() % 4;
  const uint8_t flags = in.Byte();
  const int res[3] = { 1 + in.Byte() % 40, 1 + in.Byte() % 40, 1 + in.Byte() % 40 };
  const int minimumSupport = 1 + in.Byte() % 8;
  const int outlierThreshold = in.Byte() % 8;
  const float smoothRadius = std::abs(in.Float());
  const float decimateRadius = std::abs(in.Float());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float p[3] = { in.Float(), in.Float(), in.Float() };
    points->InsertNextPoint(p);
    verts->InsertNextCell(1, &i);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  vtkNew<vtkFloatArray> value;
  value->SetName("Value");
  for (vtkIdType i = 0; i < n; ++i)
  {
    value->InsertNextValue(static_cast<float>(i));
  }
  cloud->GetPointData()->AddArray(value);

  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetInputData(cloud);
  smooth->SetNumberOfNeighbors(k);
  smooth->SetKernelSize(kernel);
  smooth->SetNumberOfIterations(iterations);
  smooth->SetRemoveOutliers((flags & 1) == 0);
  smooth->SetOutlierThreshold(outlierThreshold);
  smooth->SetOutputPointsPrecision((flags >> 4) % 3);
  smooth->SetMappingMode((flags >> 6) & 1);
  smooth->SetOutlierMode((flags >> 7) & 1);
  if ((flags & 2) && std::isfinite(smoothRadius))
  {
    smooth->SetRadius(smoothRadius);
  }
  smooth->Update();
  CheckFinite(smooth->GetOutput(), "vtkRBFKNNSmoothFilter");

  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetInputData(cloud);
  decimate->SetGridResolution(res[0], res[1], res[2]);
  decimate->SetNumberOfNeighbors(k);
  decimate->SetMinimumSupport(minimumSupport);
  decimate->SetOutputPointsPrecision((flags >> 4) % 3);
  if (flags & 8)
  {
    decimate->SetRadiusModeToDensityRadius();
  }
  if ((flags & 4) && std::isfinite(decimateRadius))
  {
    decimate->SetRadius(decimateRadius);
  }
  decimate->Update();
  CheckFinite(decimate->GetOutput(), "vtkGridDecimatePoints");
  return 0;
}
