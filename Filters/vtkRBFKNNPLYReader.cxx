// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPLYReader.h"

#include "rbfknnIOPLY.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <fstream>

vtkStandardNewMacro(vtkRBFKNNPLYReader);

vtkRBFKNNPLYReader::vtkRBFKNNPLYReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkRBFKNNPLYReader::~vtkRBFKNNPLYReader() = default;

int vtkRBFKNNPLYReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line))
  {
    return 0;
  }
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  return line == "ply" ? 1 : 0;
}

int vtkRBFKNNPLYReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName to read.");
    return 0;
  }
  std::string error;
  if (!rbfknn::detail::ReadPLY(this->FileName, output, error))
  {
    output->Initialize();
    vtkErrorMacro("Cannot read the PLY file " << this->FileName << ": " << error << ".");
    return 0;
  }
  return 1;
}

void vtkRBFKNNPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
