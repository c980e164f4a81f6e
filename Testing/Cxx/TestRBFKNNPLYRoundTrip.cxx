// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPLYWriter then vtkRBFKNNPLYReader, binary and ASCII, float and double
// points: every array back bit for bit (name, type, components, values), Normals
// and RGBA active, the comments kept; 64-bit integers as double and string arrays
// left out, each with a warning. Debian's own vtkPLYReader reads what the writer
// wrote: the same points, normals and colours.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestPLY.h"

#include "vtkRBFKNNPLYWriter.h"

#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLongLongArray.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace
{
constexpr vtkIdType N = 37;

template <typename A>
void AddArray(vtkPointData* pd, const char* name, int components, double scale)
{
  vtkNew<A> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(N);
  for (vtkIdType i = 0; i < N; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      a->SetComponent(i, c, std::fmod((i * 7 + c * 3) * scale, 100.0) - (scale < 1 ? 50 : 0));
    }
  }
  pd->AddArray(a);
}

vtkSmartPointer<vtkPolyData> MakeCloud(int pointType)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType);
  for (vtkIdType i = 0; i < N; ++i)
  {
    points->InsertNextPoint(std::sin(0.1 * i) / 3.0, i * 1e-7 + 1e5, -1.0 / (i + 1));
  }
  cloud->SetPoints(points);
  vtkPointData* pd = cloud->GetPointData();
  AddArray<vtkFloatArray>(pd, "Normals", 3, 0.013);
  pd->SetActiveNormals("Normals");
  AddArray<vtkUnsignedCharArray>(pd, "RGBA", 4, 3);
  pd->SetActiveScalars("RGBA");
  AddArray<vtkSignedCharArray>(pd, "schar", 1, 1);
  AddArray<vtkCharArray>(pd, "char", 1, 1);
  AddArray<vtkUnsignedCharArray>(pd, "uchar3", 3, 5);
  AddArray<vtkShortArray>(pd, "short", 1, 0.7);
  AddArray<vtkUnsignedShortArray>(pd, "ushort", 1, 11);
  AddArray<vtkIntArray>(pd, "int", 2, 0.3);
  AddArray<vtkUnsignedIntArray>(pd, "uint", 1, 13);
  AddArray<vtkFloatArray>(pd, "confidence", 1, 0.01);
  AddArray<vtkFloatArray>(pd, "Curvature", 1, 1.0 / 3.0);
  AddArray<vtkDoubleArray>(pd, "intensity", 1, 1.0 / 7.0);
  AddArray<vtkDoubleArray>(pd, "tensor", 9, 0.1);
  vtkNew<vtkStringArray> comments;
  comments->SetName("Comments");
  comments->InsertNextValue("made by TestRBFKNNPLYRoundTrip");
  comments->InsertNextValue("a second comment");
  cloud->GetFieldData()->AddArray(comments);
  return cloud;
}

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  return a && b && a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() &&
    a->GetNumberOfTuples() == b->GetNumberOfTuples() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      static_cast<std::size_t>(a->GetDataSize()) * a->GetDataTypeSize()) == 0;
}

std::string Write(vtkPolyData* cloud, bool binary, const char* name, vtkTest::ErrorObserver* o)
{
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNPLYRoundTrip-" + name;
  vtkNew<vtkRBFKNNPLYWriter> writer;
  writer->SetInputData(cloud);
  writer->SetFileName(path.c_str());
  writer->SetDataMode(binary ? vtkRBFKNNPLYWriter::BINARY : vtkRBFKNNPLYWriter::ASCII);
  writer->AddObserver(vtkCommand::ErrorEvent, o);
  writer->AddObserver(vtkCommand::WarningEvent, o);
  writer->Write();
  return path;
}

int RoundTrip(int pointType, bool binary, vtkTest::ErrorObserver* o)
{
  auto cloud = MakeCloud(pointType);
  o->Clear();
  const std::string path = Write(cloud, binary, binary ? "b.ply" : "a.ply", o);
  RBFKNN_CHECK(!o->GetError() && !o->GetWarning());
  auto out = rbfknn_test::ReadPLY(path, o);
  RBFKNN_CHECK(!o->GetError());
  RBFKNN_CHECK(out->GetNumberOfPoints() == N && out->GetNumberOfVerts() == N);
  RBFKNN_CHECK(SameBits(out->GetPoints()->GetData(), cloud->GetPoints()->GetData()));
  vtkPointData* in = cloud->GetPointData();
  vtkPointData* pd = out->GetPointData();
  RBFKNN_CHECK(pd->GetNumberOfArrays() == in->GetNumberOfArrays());
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    const char* name = in->GetArrayName(a);
    vtkDataArray* back = pd->GetArray(name);
    // vtkCharArray has no PLY type of its own: it comes back as signed char.
    const bool isChar = in->GetArray(a)->GetDataType() == VTK_CHAR;
    std::printf("%s: %s\n", name, back ? back->GetDataTypeAsString() : "missing");
    RBFKNN_CHECK(
      back && (isChar ? back->GetDataType() == VTK_SIGNED_CHAR : SameBits(back, in->GetArray(a))));
  }
  RBFKNN_CHECK(pd->GetNormals() && std::string(pd->GetNormals()->GetName()) == "Normals");
  RBFKNN_CHECK(pd->GetScalars() && std::string(pd->GetScalars()->GetName()) == "RGBA");
  vtkStringArray* comments =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("Comments"));
  RBFKNN_CHECK(comments && comments->GetNumberOfValues() == 2);
  RBFKNN_CHECK(comments->GetValue(1) == "a second comment");

  // Debian's vtkPLYReader reads the same file: points, normals and colours.
  vtkNew<vtkPLYReader> vtk;
  vtk->SetFileName(path.c_str());
  vtk->Update();
  vtkPolyData* theirs = vtk->GetOutput();
  RBFKNN_CHECK(theirs->GetNumberOfPoints() == N);
  vtkDataArray* colors = theirs->GetPointData()->GetArray("RGBA")
    ? theirs->GetPointData()->GetArray("RGBA")
    : theirs->GetPointData()->GetScalars();
  RBFKNN_CHECK(colors && colors->GetNumberOfComponents() >= 3);
  for (vtkIdType i = 0; i < N; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(
        static_cast<float>(theirs->GetPoint(i)[c]) == static_cast<float>(cloud->GetPoint(i)[c]));
      RBFKNN_CHECK(theirs->GetPointData()->GetNormals()->GetComponent(i, c) ==
        in->GetNormals()->GetComponent(i, c));
      RBFKNN_CHECK(colors->GetComponent(i, c) == in->GetScalars()->GetComponent(i, c));
    }
  }
  return EXIT_SUCCESS;
}

/// What PLY cannot hold: a 64-bit integer array as double, a string array left out.
int Unwritable(vtkTest::ErrorObserver* o)
{
  auto cloud = MakeCloud(VTK_FLOAT);
  vtkNew<vtkLongLongArray> ids;
  ids->SetName("ids");
  vtkNew<vtkStringArray> labels;
  labels->SetName("labels");
  for (vtkIdType i = 0; i < N; ++i)
  {
    ids->InsertNextValue((1LL << 40) + i);
    labels->InsertNextValue("point");
  }
  cloud->GetPointData()->AddArray(ids);
  cloud->GetPointData()->AddArray(labels);
  o->Clear();
  const std::string path = Write(cloud, true, "unwritable.ply", o);
  const std::string warning = rbfknn_test::MessageText(o->GetWarningMessage());
  std::printf("%s\n", warning.c_str());
  RBFKNN_CHECK(!o->GetError() && o->GetWarning());
  RBFKNN_CHECK(warning.find("labels") != std::string::npos);
  RBFKNN_CHECK(warning.find("as double") != std::string::npos);
  auto out = rbfknn_test::ReadPLY(path, o);
  vtkDataArray* back = out->GetPointData()->GetArray("ids");
  RBFKNN_CHECK(back && back->GetDataType() == VTK_DOUBLE);
  RBFKNN_CHECK(back->GetComponent(5, 0) == static_cast<double>((1LL << 40) + 5));
  RBFKNN_CHECK(!out->GetPointData()->GetAbstractArray("labels"));
  return EXIT_SUCCESS;
}

/// A file that cannot be opened is an error.
int Unopenable(vtkTest::ErrorObserver* o)
{
  vtkNew<vtkRBFKNNPLYWriter> writer;
  writer->SetInputData(MakeCloud(VTK_FLOAT));
  writer->SetFileName((std::string(RBFKNN_TEST_TEMP_DIR) + "/no/such/folder.ply").c_str());
  writer->AddObserver(vtkCommand::ErrorEvent, o);
  o->Clear();
  writer->Write();
  RBFKNN_CHECK(o->GetError() && writer->GetErrorCode() != 0);
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNPLYRoundTrip(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  int failed = 0;
  for (int pointType : { VTK_FLOAT, VTK_DOUBLE })
  {
    for (bool binary : { true, false })
    {
      if (RoundTrip(pointType, binary, o) != EXIT_SUCCESS)
      {
        std::fprintf(stderr, "round trip %s points, %s\n",
          pointType == VTK_FLOAT ? "float" : "double", binary ? "binary" : "ascii");
        ++failed;
      }
    }
  }
  failed += Unwritable(o) != EXIT_SUCCESS;
  failed += Unopenable(o) != EXIT_SUCCESS;
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
