// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPLYWriter.h"

#include "rbfknnIOPLYWrite.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

vtkStandardNewMacro(vtkRBFKNNPLYWriter);

vtkRBFKNNPLYWriter::vtkRBFKNNPLYWriter() = default;

vtkRBFKNNPLYWriter::~vtkRBFKNNPLYWriter() = default;

vtkPointSet* vtkRBFKNNPLYWriter::GetInput()
{
  return vtkPointSet::SafeDownCast(this->Superclass::GetInput());
}

int vtkRBFKNNPLYWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkRBFKNNPLYWriter::WriteData()
{
  vtkPointSet* input = this->GetInput();
  if (!input)
  {
    vtkErrorMacro("The input is not a point set.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName to write.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  std::string error;
  std::string warning;
  if (!rbfknn::detail::WritePLY(input, this->DataMode == BINARY, this->FileName, error, warning))
  {
    vtkErrorMacro("Cannot write the PLY file " << this->FileName << ": " << error << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("PLY file " << this->FileName << ": " << warning << ".");
  }
}

void vtkRBFKNNPLYWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "DataMode: " << (this->DataMode == BINARY ? "Binary" : "Ascii") << "\n";
}
