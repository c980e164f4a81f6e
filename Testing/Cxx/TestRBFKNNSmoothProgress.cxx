// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Progress events come from inside the per-point loop, in order; an abort requested
// from a progress observer stops the filter early with an empty output.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
struct Record
{
  std::vector<double> Values;
  bool Abort = false;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* record = static_cast<Record*>(clientData);
  const double value = *static_cast<double*>(callData);
  record->Values.push_back(value);
  if (record->Abort && value > 0.0)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}
} // namespace

int TestRBFKNNSmoothProgress(int, char*[])
{
  auto cloud = rbfknn_test::MakeCloud(rbfknn_test::NoisySphere(40000, 1.0, 0.01, 71));
  Record record;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(OnProgress);
  callback->SetClientData(&record);
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfIterations(3);
  filter->AddObserver(vtkCommand::ProgressEvent, callback);
  auto out = rbfknn_test::Run(filter, cloud);
  size_t inside = 0;
  for (size_t i = 0; i < record.Values.size(); ++i)
  {
    inside += (record.Values[i] > 0.0 && record.Values[i] < 1.0) ? 1 : 0;
    RBFKNN_CHECK(i == 0 || record.Values[i] >= record.Values[i - 1]);
  }
  std::printf("%zu progress events, %zu strictly inside (0, 1)\n", record.Values.size(), inside);
  RBFKNN_CHECK(inside >= 10);
  RBFKNN_CHECK(out->GetNumberOfPoints() == 40000);

  // Abort at the first progress event past 0.
  record = Record();
  record.Abort = true;
  filter->Modified();
  out = rbfknn_test::Run(filter, cloud);
  std::printf("aborted after %zu progress events, output %lld points\n", record.Values.size(),
    static_cast<long long>(out->GetNumberOfPoints()));
  RBFKNN_CHECK(out->GetNumberOfPoints() == 0);
  RBFKNN_CHECK(record.Values.size() <= 8);

  // The next run, with the abort flag cleared, works again.
  filter->SetAbortExecute(0);
  filter->Modified();
  record = Record();
  out = rbfknn_test::Run(filter, cloud);
  RBFKNN_CHECK(out->GetNumberOfPoints() == 40000);
  return EXIT_SUCCESS;
}
