// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNTextReader.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOText.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <fstream>

vtkStandardNewMacro(vtkRBFKNNTextReader);

vtkRBFKNNTextReader::vtkRBFKNNTextReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkRBFKNNTextReader::~vtkRBFKNNTextReader() = default;

int vtkRBFKNNTextReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  char bytes[4096];
  if (!in)
  {
    return 0;
  }
  in.read(bytes, sizeof(bytes));
  const std::streamsize n = in.gcount();
  return n > 0 && std::find(bytes, bytes + n, '\0') == bytes + n ? 1 : 0;
}

int vtkRBFKNNTextReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return rbfknn::detail::ReadPointCloud(this, this->FileName, vtkPolyData::GetData(outputVector),
    "text", [&](vtkPolyData* output, std::string& error, std::string& warning)
    { return rbfknn::detail::ReadText(this->FileName, output, error, warning); });
}

void vtkRBFKNNTextReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
