// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPCDWriter then vtkRBFKNNPCDReader, DATA binary and ascii, float and double
// points: the points and every array come back bit for bit (NaN, -0, the extremes of
// each integer type included), under their names, with the viewpoint.
#include "vtkRBFKNNPCDWriter.h"

#include "rbfknnTestHelpers.h"
#include "rbfknnTestPCD.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkLongLongArray.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedLongLongArray.h"
#include "vtkUnsignedShortArray.h"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

namespace
{
template <typename ArrayT>
void AddArray(vtkPolyData* cloud, const char* name, int components, unsigned seed)
{
  using T = typename ArrayT::ValueType;
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(cloud->GetNumberOfPoints());
  std::mt19937 random(seed);
  for (vtkIdType v = 0; v < array->GetNumberOfValues(); ++v)
  {
    T value;
    if constexpr (std::is_floating_point<T>::value)
    {
      value = static_cast<T>(std::uniform_real_distribution<double>(-1e3, 1e3)(random));
    }
    else
    {
      value = static_cast<T>(random());
    }
    if (v % 7 == 1)
    {
      value = std::numeric_limits<T>::max();
    }
    else if (v % 7 == 2)
    {
      value = std::numeric_limits<T>::lowest();
    }
    array->SetValue(v, value);
  }
  cloud->GetPointData()->AddArray(array);
}

vtkSmartPointer<vtkPolyData> MakeCloud(int pointType)
{
  const int n = 500;
  auto pts = rbfknn_test::UniformBox(n, -5.0, 5.0, 7);
  pts[3] = { std::numeric_limits<double>::quiet_NaN(), 0.0, -0.0 };
  pts[4] = { 1e-30, -3e38, 3e38 };
  auto cloud = rbfknn_test::MakeCloud(pts, pointType == VTK_FLOAT);
  vtkPointData* pd = cloud->GetPointData();
  AddArray<vtkFloatArray>(cloud, "Normals", 3, 1);
  pd->SetNormals(pd->GetArray("Normals"));
  AddArray<vtkUnsignedCharArray>(cloud, "RGB", 3, 2);
  AddArray<vtkUnsignedCharArray>(cloud, "RGBA", 4, 3);
  AddArray<vtkDoubleArray>(cloud, "Curvature", 1, 4);
  AddArray<vtkFloatArray>(cloud, "intensity", 1, 5);
  AddArray<vtkUnsignedIntArray>(cloud, "label", 1, 6);
  AddArray<vtkUnsignedShortArray>(cloud, "ring", 1, 7);
  AddArray<vtkShortArray>(cloud, "short", 2, 8);
  AddArray<vtkSignedCharArray>(cloud, "tiny", 1, 9);
  AddArray<vtkUnsignedCharArray>(cloud, "flag", 1, 10);
  AddArray<vtkIntArray>(cloud, "int", 1, 11);
  AddArray<vtkLongLongArray>(cloud, "big", 1, 12);
  AddArray<vtkUnsignedLongLongArray>(cloud, "ubig", 1, 13);
  AddArray<vtkFloatArray>(cloud, "fpfh", 33, 14);
  AddArray<vtkDoubleArray>(cloud, "two_doubles", 2, 15);
  const double viewpoint[7] = { 1.5, -2.25, 3.0, 0.5, 0.5, -0.5, 0.5 };
  vtkNew<vtkDoubleArray> vp;
  vp->SetName("Viewpoint");
  vp->SetNumberOfComponents(7);
  vp->InsertNextTuple(viewpoint);
  cloud->GetFieldData()->AddArray(vp);
  return cloud;
}

bool SameBytes(vtkDataArray* a, vtkDataArray* b)
{
  return a && b && a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() &&
    a->GetNumberOfTuples() == b->GetNumberOfTuples() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      a->GetNumberOfValues() * a->GetDataTypeSize()) == 0;
}

int RoundTrip(int pointType, int mode, vtkTest::ErrorObserver* observer)
{
  auto cloud = MakeCloud(pointType);
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNPCDRoundTrip" +
    (mode == vtkRBFKNNPCDWriter::BINARY ? "-binary" : "-ascii") +
    (pointType == VTK_FLOAT ? "-float" : "-double") + ".pcd";
  vtkNew<vtkRBFKNNPCDWriter> writer;
  writer->SetInputData(cloud);
  writer->SetFileName(path.c_str());
  writer->SetDataMode(mode);
  writer->AddObserver(vtkCommand::ErrorEvent, observer);
  writer->AddObserver(vtkCommand::WarningEvent, observer);
  RBFKNN_CHECK(writer->Write() == 1);
  auto back = rbfknn_test::ReadPCD(path, observer);
  RBFKNN_CHECK(!observer->GetError() && !observer->GetWarning());
  RBFKNN_CHECK(back->GetNumberOfPoints() == cloud->GetNumberOfPoints());
  RBFKNN_CHECK(back->GetNumberOfVerts() == cloud->GetNumberOfPoints());
  RBFKNN_CHECK(SameBytes(back->GetPoints()->GetData(), cloud->GetPoints()->GetData()));
  vtkPointData* in = cloud->GetPointData();
  RBFKNN_CHECK(back->GetPointData()->GetNumberOfArrays() == in->GetNumberOfArrays());
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    const char* name = in->GetArrayName(a);
    if (!SameBytes(in->GetArray(a), back->GetPointData()->GetArray(name)))
    {
      std::fprintf(stderr, "array %s differs\n", name);
      return EXIT_FAILURE;
    }
  }
  RBFKNN_CHECK(back->GetPointData()->GetNormals() == back->GetPointData()->GetArray("Normals"));
  RBFKNN_CHECK(SameBytes(
    back->GetFieldData()->GetArray("Viewpoint"), cloud->GetFieldData()->GetArray("Viewpoint")));
  RBFKNN_CHECK(back->GetFieldData()->GetArray("ScannerPosition")->GetComponent(0, 1) == -2.25);
  std::printf("%s, %s points: %d arrays bit for bit\n", mode ? "binary" : "ascii",
    pointType == VTK_FLOAT ? "float" : "double", in->GetNumberOfArrays());
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNPCDRoundTrip(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> observer;
  for (int mode : { vtkRBFKNNPCDWriter::BINARY, vtkRBFKNNPCDWriter::ASCII })
  {
    for (int type : { VTK_FLOAT, VTK_DOUBLE })
    {
      if (RoundTrip(type, mode, observer) != EXIT_SUCCESS)
      {
        std::fprintf(stderr, "%s\n", rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
        return EXIT_FAILURE;
      }
    }
  }
  // A name with blanks becomes a field name with underscores; a taken name gets a suffix.
  auto cloud = rbfknn_test::MakeCloud(rbfknn_test::UniformBox(10, 0, 1, 3));
  AddArray<vtkFloatArray>(cloud, "signal strength", 1, 1);
  AddArray<vtkFloatArray>(cloud, "x", 1, 2);
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNPCDRoundTrip-names.pcd";
  vtkNew<vtkRBFKNNPCDWriter> writer;
  writer->SetInputData(cloud);
  writer->SetFileName(path.c_str());
  RBFKNN_CHECK(writer->Write() == 1);
  auto back = rbfknn_test::ReadPCD(path, observer);
  RBFKNN_CHECK(back->GetPointData()->GetArray("signal_strength"));
  RBFKNN_CHECK(back->GetPointData()->GetArray("x_2"));
  // A file that cannot be written is an error.
  vtkNew<vtkRBFKNNPCDWriter> bad;
  bad->SetInputData(cloud);
  bad->SetFileName("/nonexistent-folder/x.pcd");
  bad->AddObserver(vtkCommand::ErrorEvent, observer);
  RBFKNN_CHECK(bad->Write() == 0 && observer->GetError());
  std::printf("names and an unwritable file: %s\n",
    rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
  return EXIT_SUCCESS;
}
