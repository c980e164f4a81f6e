// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the PCD tests share: the path of a file of Testing/Data/PCD (the folder
 * RBFKNN_PCD_DATA_DIR, a compile definition), reading a file with the errors and
 * warnings caught, and a float's bits.
 */
#ifndef rbfknnTestPCD_h
#define rbfknnTestPCD_h

#include "rbfknnTestHelpers.h"
#include "vtkRBFKNNPCDReader.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace rbfknn_test
{
inline std::string PCDPath(const char* name)
{
  return std::string(RBFKNN_PCD_DATA_DIR) + "/" + name;
}

/// The reader's output for `path`; its errors and warnings go to `observer`.
inline vtkSmartPointer<vtkPolyData> ReadPCD(
  const std::string& path, vtkTest::ErrorObserver* observer)
{
  return ReadObserved<vtkRBFKNNPCDReader>(path, observer);
}

inline std::uint32_t FloatBits(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

/// Component c of tuple i of the point-data array `name` (0 without it).
inline double Value(vtkPolyData* data, const char* name, vtkIdType i, int c = 0)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array ? array->GetComponent(i, c) : 0.0;
}
} // namespace rbfknn_test

#endif
