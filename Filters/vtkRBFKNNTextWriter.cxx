// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNTextWriter.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOText.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

#include <cctype>

vtkStandardNewMacro(vtkRBFKNNTextWriter);

vtkRBFKNNTextWriter::vtkRBFKNNTextWriter() = default;

vtkRBFKNNTextWriter::~vtkRBFKNNTextWriter() = default;

vtkPointSet* vtkRBFKNNTextWriter::GetInput()
{
  return vtkPointSet::SafeDownCast(this->Superclass::GetInput());
}

int vtkRBFKNNTextWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

namespace
{
bool EndsWithCSV(const std::string& name)
{
  if (name.size() < 4)
  {
    return false;
  }
  std::string tail = name.substr(name.size() - 4);
  for (char& c : tail)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return tail == ".csv";
}
} // namespace

void vtkRBFKNNTextWriter::WriteData()
{
  const char separator =
    this->Separator == COMMA || (this->Separator == BY_EXTENSION && EndsWithCSV(this->FileName))
    ? ','
    : ' ';
  this->SetErrorCode(rbfknn::detail::WritePointSet(this, this->GetInput(), this->FileName, "text",
    [&](vtkPointSet* input, std::string& error, std::string& warning)
    { return rbfknn::detail::WriteText(input, separator, this->FileName, error, warning); }));
}

void vtkRBFKNNTextWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const names[] = { "ByExtension", "Comma", "Space" };
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "Separator: " << names[this->Separator] << "\n";
}
