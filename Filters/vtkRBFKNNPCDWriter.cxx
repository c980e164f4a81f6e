// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPCDWriter.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOPCD.h"

#include "vtkAlgorithm.h"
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
  this->SetErrorCode(rbfknn::detail::WritePointSet(this, this->GetInput(), this->FileName, "PCD",
    [&](vtkPointSet* input, std::string& error, std::string& warning)
    { return rbfknn::detail::WritePCD(input, this->DataMode == BINARY, this->FileName, error, warning); }));
}

void vtkRBFKNNPCDWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "DataMode: " << (this->DataMode == BINARY ? "Binary" : "Ascii") << "\n";
}
