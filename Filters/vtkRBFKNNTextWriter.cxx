// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNTextWriter.h"

#include "rbfknnIOText.h"

#include "vtkAlgorithm.h"
#include "vtkErrorCode.h"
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
  const bool comma =
    this->Separator == COMMA || (this->Separator == BY_EXTENSION && EndsWithCSV(this->FileName));
  std::string error;
  std::string warning;
  if (!rbfknn::detail::WriteText(input, comma ? ',' : ' ', this->FileName, error, warning))
  {
    vtkErrorMacro("Cannot write the text file " << this->FileName << ": " << error << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("Text file " << this->FileName << ": " << warning << ".");
  }
}

void vtkRBFKNNTextWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const names[] = { "ByExtension", "Comma", "Space" };
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
  os << indent << "Separator: " << names[this->Separator] << "\n";
}
