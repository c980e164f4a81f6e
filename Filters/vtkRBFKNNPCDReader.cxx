// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNPCDReader.h"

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
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName to read.");
    return 0;
  }
  std::string error;
  std::string warning;
  if (!rbfknn::detail::ReadPCD(this->FileName, output, error, warning))
  {
    output->Initialize();
    vtkErrorMacro("Cannot read the PCD file " << this->FileName << ": " << error << ".");
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("PCD file " << this->FileName << ": " << warning << ".");
  }
  return 1;
}

void vtkRBFKNNPCDReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
