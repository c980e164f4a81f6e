// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPLYReader.h"

#include "rbfknnIOFile.h"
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
  return rbfknn::detail::ReadPointCloud(this, this->FileName, vtkPolyData::GetData(outputVector),
    "PLY", [&](vtkPolyData* output, std::string& error, std::string& /* no warnings */)
    { return rbfknn::detail::ReadPLY(this->FileName, output, error); });
}

void vtkRBFKNNPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
