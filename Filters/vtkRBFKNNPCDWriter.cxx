// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPCDWriter.h"

#include "rbfknnIOPCD.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

vtkStandardNewMacro(vtkRBFKNNPCDWriter);

vtkRBFKNNPCDWriter::vtkRBFKNNPCDWriter() = default;

vtkRBFKNNPCDWriter::~vtkRBFKNNPCDWriter() = default;

vtkPointSet* vtkRBFKNNPCDWriter::GetInput()
{
  return vtkPointSet::SafeDownCast(this->Superclass::GetInput());
}

int vtkRBFKNNPCDWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkRBFKNNPCDWriter::WriteData()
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
  if (!rbfknn::detail::WritePCD(input, this->DataMode == BINARY, this->FileName, error, warning))
  {
    vtkErrorMacro("Cannot write the PCD file " << this->FileName << ": " << error << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("PCD file " << this->FileName << ": " << warning << ".");
  }
}

void vtkRBFKNNPCDWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "DataMode: " << (this->DataMode == BINARY ? "Binary" : "Ascii") << "\n";
}
