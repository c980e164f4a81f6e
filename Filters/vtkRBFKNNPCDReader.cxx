// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPCDReader.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOPCD.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <fstream>

vtkStandardNewMacro(vtkRBFKNNPCDReader);

vtkRBFKNNPCDReader::vtkRBFKNNPCDReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkRBFKNNPCDReader::~vtkRBFKNNPCDReader() = default;

int vtkRBFKNNPCDReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line))
  {
    return 0;
  }
  for (const char* start : { "#", "VERSION", "FIELDS", "COLUMNS" })
  {
    if (line.rfind(start, 0) == 0)
    {
      return 1;
    }
  }
  return 0;
}

int vtkRBFKNNPCDReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return rbfknn::detail::ReadPointCloud(this, this->FileName, vtkPolyData::GetData(outputVector),
    "PCD", [&](vtkPolyData* output, std::string& error, std::string& warning)
    { return rbfknn::detail::ReadPCD(this->FileName, output, error, warning); });
}

void vtkRBFKNNPCDReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
