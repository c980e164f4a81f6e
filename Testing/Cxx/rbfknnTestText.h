// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the text-cloud tests share: the path of a file of Testing/Data/Text (the folder
 * RBFKNN_TEXT_DATA_DIR, a compile definition), a small file written into the temporary
 * folder, and reading a file with the errors and warnings caught.
 */
#ifndef rbfknnTestText_h
#define rbfknnTestText_h

#include "rbfknnTestHelpers.h"
#include "vtkRBFKNNTextReader.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <fstream>
#include <string>

namespace rbfknn_test
{
inline std::string TextPath(const char* name)
{
  return std::string(RBFKNN_TEXT_DATA_DIR) + "/" + name;
}

/// The reader's output for `path`; its errors and warnings go to `observer`.
inline vtkSmartPointer<vtkPolyData> ReadText(
  const std::string& path, vtkTest::ErrorObserver* observer)
{
  return ReadObserved<vtkRBFKNNTextReader>(path, observer);
}

/// The point-data array `name` has `components` components of VTK type `type`.
inline bool HasArray(vtkPolyData* data, const char* name, int components, int type)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array && array->GetNumberOfComponents() == components && array->GetDataType() == type &&
    array->GetNumberOfTuples() == data->GetNumberOfPoints();
}
} // namespace rbfknn_test

#endif
