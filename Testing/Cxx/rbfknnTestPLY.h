// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the PLY tests share: the path of a file of Testing/Data/PLY (the folder
 * RBFKNN_PLY_DATA_DIR, a compile definition), reading a file with vtkRBFKNNPLYReader
 * with the errors and warnings caught.
 */
#ifndef rbfknnTestPLY_h
#define rbfknnTestPLY_h

#include "rbfknnTestHelpers.h"
#include "vtkRBFKNNPLYReader.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <string>

namespace rbfknn_test
{
inline std::string PLYPath(const char* name)
{
  return std::string(RBFKNN_PLY_DATA_DIR) + "/" + name;
}

/// The reader's output for `path`; its errors and warnings go to `observer`.
inline vtkSmartPointer<vtkPolyData> ReadPLY(
  const std::string& path, vtkTest::ErrorObserver* observer)
{
  return ReadObserved<vtkRBFKNNPLYReader>(path, observer);
}
} // namespace rbfknn_test

#endif
