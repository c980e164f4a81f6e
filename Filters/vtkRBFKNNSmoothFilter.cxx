// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnSharedOutput.h"
#include "rbfknnSmoothKernel.h"
#include "rbfknnSmoothOutliers.h"
#include "rbfknnSmoothRun.h"

#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkRBFKNNSmoothFilter);

//------------------------------------------------------------------------------
vtkRBFKNNSmoothFilter::vtkRBFKNNSmoothFilter() = default;

//------------------------------------------------------------------------------
vtkRBFKNNSmoothFilter::~vtkRBFKNNSmoothFilter() = default;

//------------------------------------------------------------------------------
int vtkRBFKNNSmoothFilter::GetMappingMatrixSide(int numberOfNeighbors)
{
  return rbfknn::detail::SpiralKernel::MatrixSide(numberOfNeighbors);
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetMappingModeAsString()
{
  return this->MappingMode == TANGENT_PLANE ? "TangentPlane" : "Distance";
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetOutlierModeAsString()
{
  return rbfknn::detail::MakeOutlierRule(this->OutlierMode, rbfknn::detail::OutlierSettings())
    ->Name();
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetNormalOrientationModeAsString()
{
  switch (this->NormalOrientationMode)
  {
    case VIEWPOINT:
      return "Viewpoint";
    case CONSISTENT:
      return "Consistent";
    default:
      return "None";
  }
}

//------------------------------------------------------------------------------
int vtkRBFKNNSmoothFilter::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;
  this->EstimatedNoise = 0.0;
  this->IterationsDone = 0.0;
  this->UsedViewpoint = "";
  if (this->OutlierMode == NEIGHBOR_COUNT && this->RemoveOutliers &&
    this->NumberOfNeighbors < this->OutlierThreshold)
  {
    // Every neighbourhood would hold fewer than the threshold: an empty output.
    vtkErrorMacro("NumberOfNeighbors ("
      << this->NumberOfNeighbors << ") is below OutlierThreshold (" << this->OutlierThreshold
      << "): every point would be removed as an outlier. Use "
         "at least "
      << this->OutlierThreshold << " neighbours, or a lower OutlierThreshold.");
    return 0;
  }
  rbfknn::detail::SmoothRun run(this, input, this->HaloTraffic);
  if (!run.Normalize())
  {
    return 0;
  }
  bool completed = true;
  if (run.IsNormalized())
  {
    this->ComputedRadius = run.Radius();
    completed = run.Passes() && run.Normals();
    this->EstimatedNoise = run.GetEstimatedNoise();
    this->IterationsDone = run.GetIterationsDone();
    this->AddCandidatesExamined(run.GetCandidatesExamined());
    run.ToDataUnits();
  }
  else if (run.GetGlobalCount() > 0)
  {
    // All points equal: nothing to smooth, the points pass through.
    this->ComputedRadius = this->Radius;
  }
  if (!completed) // aborted
  {
    output->Initialize();
    return 1;
  }
  run.WriteOutput(input, output);
  this->UsedViewpoint = run.GetFacedViewpoint();
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "RBFKNNRadius", &this->ComputedRadius, 1);
  if (this->NumberOfIterations == AUTOMATIC_ITERATIONS)
  {
    rbfknn::detail::AddFieldArray(
      output->GetFieldData(), "RBFKNNEstimatedNoise", &this->EstimatedNoise, 1);
    rbfknn::detail::AddFieldArray(
      output->GetFieldData(), "RBFKNNIterations", &this->IterationsDone, 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkRBFKNNSmoothFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "SigmaScale: " << this->SigmaScale << "\n";
  os << indent << "InitialRadius: " << this->InitialRadius << "\n";
  os << indent << "RadiusStep: " << this->RadiusStep << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "OutlierThreshold: " << this->OutlierThreshold << "\n";
  os << indent << "RemoveOutliers: " << (this->RemoveOutliers ? "On" : "Off") << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "MappingMode: " << this->GetMappingModeAsString() << "\n";
  os << indent << "FeaturePreserving: " << (this->FeaturePreserving ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "OutlierMode: " << this->GetOutlierModeAsString() << "\n";
  os << indent << "OutlierDeviations: " << this->OutlierDeviations << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "NormalOrientationMode: " << this->GetNormalOrientationModeAsString() << "\n";
  os << indent << "Viewpoint: (" << this->Viewpoint[0] << ", " << this->Viewpoint[1] << ", "
     << this->Viewpoint[2] << ")\n";
  os << indent << "UseScannerPosition: " << (this->UseScannerPosition ? "On" : "Off") << "\n";
  os << indent << "ComputeDisplacement: " << (this->ComputeDisplacement ? "On" : "Off") << "\n";
  os << indent << "ComputeOutlierFlags: " << (this->ComputeOutlierFlags ? "On" : "Off") << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "EstimatedNoise: " << this->EstimatedNoise << "\n";
  os << indent << "IterationsDone: " << this->IterationsDone << "\n";
}
