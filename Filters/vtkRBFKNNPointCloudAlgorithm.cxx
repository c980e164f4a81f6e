// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPointCloudAlgorithm.h"

#include "rbfknnSMPScope.h"

#include "vtkAbstractPointLocator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkKdTreePointLocator.h"
#include "vtkMultiProcessController.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkCxxSetObjectMacro(vtkRBFKNNPointCloudAlgorithm, Locator, vtkAbstractPointLocator);
vtkCxxSetObjectMacro(vtkRBFKNNPointCloudAlgorithm, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkRBFKNNPointCloudAlgorithm::vtkRBFKNNPointCloudAlgorithm()
{
  this->DefaultLocator = vtkKdTreePointLocator::New();
  this->SetLocator(this->DefaultLocator);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkRBFKNNPointCloudAlgorithm::~vtkRBFKNNPointCloudAlgorithm()
{
  this->SetLocator(nullptr);
  this->SetController(nullptr);
  this->DefaultLocator->Delete();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkRBFKNNPointCloudAlgorithm::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->Locator)
  {
    mtime = std::max(mtime, this->Locator->GetMTime());
  }
  return mtime;
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be a vtkPointSet.");
    return 0;
  }
  // All the work, serial parts included, on a parallel vtkSMPTools backend.
  int status = 0;
  rbfknn::detail::RunOnParallelBackend([&]() { status = this->Execute(input, output); });
  return status;
}

//------------------------------------------------------------------------------
void vtkRBFKNNPointCloudAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
