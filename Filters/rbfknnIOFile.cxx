// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOFile.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <new>

namespace rbfknn
{
namespace detail
{
namespace
{
template <typename Container>
bool LoadInto(const std::string& fileName, Container& content, std::string& error)
{
  std::error_code code;
  const auto status = std::filesystem::status(fileName, code);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
  {
    error = "it is not a regular file";
    return false;
  }
  std::ifstream in(fileName, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  if (size < 0)
  {
    error = "cannot open the file";
    return false;
  }
  content.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(&content[0]), size))
  {
    error = "cannot read the file";
    return false;
  }
  return true;
}
} // namespace

bool LoadFile(const std::string& fileName, std::vector<unsigned char>& bytes, std::string& error)
{
  return LoadInto(fileName, bytes, error);
}

bool LoadFile(const std::string& fileName, std::string& text, std::string& error)
{
  return LoadInto(fileName, text, error);
}

std::string UniqueName(const std::string& wanted, std::set<std::string>& taken)
{
  std::string name = wanted.empty() ? "array" : wanted;
  for (char& c : name)
  {
    c = std::isgraph(static_cast<unsigned char>(c)) ? c : '_';
  }
  std::string unique = name;
  for (int k = 2; taken.count(unique); ++k)
  {
    unique = name + "_" + std::to_string(k);
  }
  taken.insert(unique);
  return unique;
}

vtkSmartPointer<vtkDataArray> NewArray(int type, int components, vtkIdType n, const char* name)
{
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(n);
  if (array->GetNumberOfTuples() != n)
  {
    throw std::bad_alloc();
  }
  array->SetName(name);
  return array;
}

vtkSmartPointer<vtkDataArray> FloatingPoints(vtkPointSet* input)
{
  vtkSmartPointer<vtkDataArray> points =
    input->GetPoints() ? input->GetPoints()->GetData() : nullptr;
  if (points && (points->GetDataType() == VTK_FLOAT || points->GetDataType() == VTK_DOUBLE))
  {
    return points;
  }
  auto copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->SetNumberOfComponents(3);
  if (points)
  {
    copy->DeepCopy(points);
  }
  return copy;
}

int ReadPointCloud(vtkAlgorithm* reader, const std::string& fileName, vtkPolyData* output,
  const char* format, const ReadFunction& read)
{
  if (fileName.empty())
  {
    vtkErrorWithObjectMacro(reader, "No FileName to read.");
    return 0;
  }
  std::string error;
  std::string warning;
  if (!read(output, error, warning))
  {
    output->Initialize();
    vtkErrorWithObjectMacro(
      reader, "Cannot read the " << format << " file " << fileName << ": " << error << ".");
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(reader, "The " << format << " file " << fileName << ": " << warning << ".");
  }
  return 1;
}

unsigned long WritePointSet(vtkAlgorithm* writer, vtkPointSet* input, const std::string& fileName,
  const char* format, const WriteFunction& write)
{
  if (!input)
  {
    vtkErrorWithObjectMacro(writer, "The input is not a point set.");
    return vtkErrorCode::UnknownError;
  }
  if (fileName.empty())
  {
    vtkErrorWithObjectMacro(writer, "No FileName to write.");
    return vtkErrorCode::NoFileNameError;
  }
  std::string error;
  std::string warning;
  if (!write(input, error, warning))
  {
    vtkErrorWithObjectMacro(
      writer, "Cannot write the " << format << " file " << fileName << ": " << error << ".");
    return vtkErrorCode::CannotOpenFileError;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(writer, "The " << format << " file " << fileName << ": " << warning << ".");
  }
  return vtkErrorCode::NoError;
}
} // namespace detail
} // namespace rbfknn
