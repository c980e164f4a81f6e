// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPLYWriter.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOPLYWrite.h"

#include "vtkAlgorithm.h"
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
  this->SetErrorCode(rbfknn::detail::WritePointSet(this, this->GetInput(), this->FileName, "PLY",
    [&](vtkPointSet* input, std::string& error, std::string& warning)
    { return rbfknn::detail::WritePLY(input, this->DataMode == BINARY, this->FileName, error, warning); }));
}

void vtkRBFKNNPLYWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "DataMode: " << (this->DataMode == BINARY ? "Binary" : "Ascii") << "\n";
}
