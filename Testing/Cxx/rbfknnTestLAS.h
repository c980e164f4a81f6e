// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the LAS tests share: the data folder (Testing/Data/LAS, the compile definition
 * RBFKNN_LAS_DATA_DIR) and a temporary folder (RBFKNN_TEST_TEMP_DIR), reading a file with
 * its errors and warnings captured, the value of a point-data array, and files as bytes.
 */
#ifndef rbfknnTestLAS_h
#define rbfknnTestLAS_h

#include "vtkRBFKNNLASReader.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace rbfknn_test
{
inline std::string LASData(const std::string& name)
{
  return std::string(RBFKNN_LAS_DATA_DIR) + "/" + name;
}

inline std::string TempFile(const std::string& name)
{
  return std::string(RBFKNN_TEST_TEMP_DIR) + "/" + name;
}

/// The result of reading one file: the output, the reader, what it said.
struct LASRead
{
  vtkSmartPointer<vtkPolyData> Output;
  vtkSmartPointer<vtkRBFKNNLASReader> Reader;
  bool Error = false;
  bool Warning = false;
  std::string Message;
};

/// Read `path`, its errors (the reader's and the executive's) and warnings captured.
inline LASRead ReadLAS(const std::string& path)
{
  LASRead result;
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkTest::ErrorObserver> executive;
  result.Reader = vtkSmartPointer<vtkRBFKNNLASReader>::New();
  result.Reader->AddObserver(vtkCommand::ErrorEvent, observer);
  result.Reader->AddObserver(vtkCommand::WarningEvent, observer);
  result.Reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executive);
  result.Reader->SetFileName(path.c_str());
  result.Reader->Update();
  result.Output = result.Reader->GetOutput();
  result.Error = observer->GetError();
  result.Warning = observer->GetWarning();
  result.Message = result.Error ? observer->GetErrorMessage() : observer->GetWarningMessage();
  return result;
}

/// Component `c` of tuple `i` of point-data array `name`, NaN when there is none.
inline double Value(vtkPolyData* data, const char* name, vtkIdType i, int c = 0)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array && i < array->GetNumberOfTuples() && c < array->GetNumberOfComponents()
    ? array->GetComponent(i, c)
    : std::nan("");
}

inline std::vector<unsigned char> FileBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::vector<unsigned char>(
    (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::vector<unsigned char>& bytes)
{
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

/// Store `value` little-endian in `bytes` at `at`, `size` bytes.
inline void Poke(std::vector<unsigned char>& bytes, size_t at, unsigned long long value, int size)
{
  for (int b = 0; b < size; ++b, value >>= 8)
  {
    bytes[at + b] = static_cast<unsigned char>(value & 0xFF);
  }
}

} // namespace rbfknn_test

#endif
