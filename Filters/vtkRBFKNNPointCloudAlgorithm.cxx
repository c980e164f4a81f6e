// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPointCloudAlgorithm.h"

#include "rbfknnSharedDistributed.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysThreads.h"

#include "vtkAbstractPointLocator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkKdTreePointLocator.h"
#include "vtkMultiProcessController.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

vtkCxxSetObjectMacro(vtkRBFKNNPointCloudAlgorithm, Locator, vtkAbstractPointLocator);
vtkCxxSetObjectMacro(vtkRBFKNNPointCloudAlgorithm, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkRBFKNNPointCloudAlgorithm::vtkRBFKNNPointCloudAlgorithm()
  : OutputMemory(std::make_shared<rbfknn::detail::OutputMemory>())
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
  // Arrays of this filter's still alive give their memory back when freed.
  this->OutputMemory->SetKeep(false);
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
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkRBFKNNPointCloudAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    if (!output || !output->IsA(composite->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> made = vtk::TakeSmartPointer(composite->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
    }
  }
  else if (!vtkPolyData::SafeDownCast(output))
  {
    vtkNew<vtkPolyData> made;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::ExecuteOnBackend(vtkPointSet* input, vtkPolyData* output)
{
  // The previous output's arrays go first, so that they are not held next to the
  // new ones at the peak (every path writes the whole output).
  output->Initialize();
  // The output arrays' memory is kept for the next execution unless the output is
  // released once used.
  this->OutputMemory->SetKeep(!this->GetReleaseDataFlag());
  const rbfknn::detail::OutputMemoryScope memory(this->OutputMemory);
  // All the work, serial parts included, under the threading policy.
  const rbfknn::detail::ExecutionScope scope(this->ThreadingPolicy == ALL_CORES,
    this->ThreadingPolicy == ALL_CORES ? this->ThreadsPerProcess : 0);
  this->NumberOfThreadsUsed = scope.Threads();
  return this->Execute(input, output);
}

//------------------------------------------------------------------------------
int vtkRBFKNNPointCloudAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::fill_n(this->HaloTraffic, 3, vtkIdType(0));
  this->NumberOfCandidatesExamined = 0;
  // Collective under MPI: once a run, on every rank, whatever the policy.
  this->ThreadsPerProcess = rbfknn::detail::CoreShare(this->Controller);
  vtkDataObject* inputObject = vtkDataObject::GetData(inputVector[0]);
  auto* composite = vtkCompositeDataSet::SafeDownCast(inputObject);
  auto* compositeOutput = vtkCompositeDataSet::GetData(outputVector);
  if (composite && compositeOutput)
  {
    compositeOutput->CopyStructure(composite);
    const bool distributed = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
    vtkSmartPointer<vtkCompositeDataIterator> iter =
      vtk::TakeSmartPointer(composite->NewIterator());
    iter->SkipEmptyNodesOff();
    vtkNew<vtkPolyData> nothing;
    int status = 1;
    for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
    {
      vtkDataObject* block = iter->GetCurrentDataObject();
      auto* points = vtkPointSet::SafeDownCast(block);
      if (block && !points)
      {
        vtkWarningMacro("Block " << iter->GetCurrentFlatIndex() << " is a " << block->GetClassName()
                                 << ", not a point set: left empty.");
      }
      if (!points && !distributed)
      {
        continue;
      }
      vtkNew<vtkPolyData> out;
      status = this->ExecuteOnBackend(points ? points : nothing.GetPointer(), out) && status;
      if (points)
      {
        compositeOutput->SetDataSet(iter, out);
      }
    }
    return status;
  }
  vtkPointSet* input = vtkPointSet::SafeDownCast(inputObject);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be a vtkPointSet or a composite of point sets.");
    return 0;
  }
  return this->ExecuteOnBackend(input, output);
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNPointCloudAlgorithm::GetThreadingPolicyAsString()
{
  return this->ThreadingPolicy == AS_CONFIGURED ? "AsConfigured" : "AllCores";
}

//------------------------------------------------------------------------------
void vtkRBFKNNPointCloudAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ThreadingPolicy: " << this->GetThreadingPolicyAsString() << "\n";
  os << indent << "NumberOfThreadsUsed: " << this->NumberOfThreadsUsed << "\n";
}
