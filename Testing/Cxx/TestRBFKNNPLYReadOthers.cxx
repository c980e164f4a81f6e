// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPLYReader on PLY files other programs wrote (Testing/Data/PLY, README.md
// there): the vertices of meshes in all three encodings, faces before or after them,
// lists in other elements, normals, colours; the same points and normals as Debian's own
// vtkPLYReader gives, the values written in the files, and colours that
// vtkPLYWriter wrote.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestPLY.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>

namespace
{
/// Our points and normals are VTK's (which reads every coordinate as float).
int SameAsVTK(const char* name, vtkTest::ErrorObserver* o)
{
  const std::string path = rbfknn_test::PLYPath(name);
  auto ours = rbfknn_test::ReadPLY(path, o);
  vtkNew<vtkPLYReader> vtk;
  vtk->SetFileName(path.c_str());
  vtk->Update();
  vtkPolyData* theirs = vtk->GetOutput();
  std::printf("%s: %lld points\n", name, static_cast<long long>(ours->GetNumberOfPoints()));
  RBFKNN_CHECK(!o->GetError());
  RBFKNN_CHECK(ours->GetNumberOfPoints() > 0);
  RBFKNN_CHECK(ours->GetNumberOfPoints() == theirs->GetNumberOfPoints());
  RBFKNN_CHECK(ours->GetNumberOfVerts() == ours->GetNumberOfPoints());
  vtkDataArray* n = ours->GetPointData()->GetNormals();
  vtkDataArray* m = theirs->GetPointData()->GetNormals();
  RBFKNN_CHECK((n == nullptr) == (m == nullptr));
  for (vtkIdType i = 0; i < ours->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(
        static_cast<float>(ours->GetPoint(i)[c]) == static_cast<float>(theirs->GetPoint(i)[c]));
      RBFKNN_CHECK(!n || n->GetComponent(i, c) == m->GetComponent(i, c));
    }
  }
  return EXIT_SUCCESS;
}

/// The three encodings of happly's mesh (faces before the vertices): the same doubles.
int Happly(vtkTest::ErrorObserver* o)
{
  auto le = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("happly_platonic_shelf.ply"), o);
  auto be = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("happly_platonic_shelf_big_endian.ply"), o);
  auto text = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("happly_platonic_shelf_ascii.ply"), o);
  RBFKNN_CHECK(!o->GetError() && le->GetNumberOfPoints() == 50);
  RBFKNN_CHECK(le->GetPoints()->GetDataType() == VTK_DOUBLE);
  RBFKNN_CHECK(be->GetNumberOfPoints() == 50 && text->GetNumberOfPoints() == 50);
  for (vtkIdType i = 0; i < 50; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(le->GetPoint(i)[c] == be->GetPoint(i)[c]);
      RBFKNN_CHECK(std::abs(le->GetPoint(i)[c] - text->GetPoint(i)[c]) < 1e-6);
    }
  }
  // The first and last vertices, as the ASCII file writes them.
  RBFKNN_CHECK(text->GetPoint(0)[0] == -3.562626 && text->GetPoint(0)[2] == 0.613591);
  RBFKNN_CHECK(text->GetPoint(49)[0] == 6.068807 && text->GetPoint(49)[1] == 0.985759);
  vtkStringArray* comments =
    vtkStringArray::SafeDownCast(le->GetFieldData()->GetAbstractArray("Comments"));
  RBFKNN_CHECK(comments && comments->GetValue(0).rfind("Written with hapPLY", 0) == 0);
  return EXIT_SUCCESS;
}

/// rply's file: leading zeros, comments before and after the elements.
int Rply(vtkTest::ErrorObserver* o)
{
  auto out = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("rply_input.ply"), o);
  RBFKNN_CHECK(!o->GetError() && out->GetNumberOfPoints() == 3);
  RBFKNN_CHECK(out->GetPoints()->GetDataType() == VTK_FLOAT);
  const double expected[3][3] = { { -1, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 } };
  for (int i = 0; i < 3; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(out->GetPoint(i)[c] == expected[i][c]);
    }
  }
  vtkStringArray* comments =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("Comments"));
  RBFKNN_CHECK(comments && comments->GetNumberOfValues() == 2);
  RBFKNN_CHECK(comments->GetValue(1) == "this is our last comment");
  RBFKNN_CHECK(out->GetPointData()->GetNumberOfArrays() == 0);
  return EXIT_SUCCESS;
}

/// trimesh's file: an element of lists and a scalar after the vertices is skipped.
int Trimesh(vtkTest::ErrorObserver* o)
{
  auto out = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("trimesh_points_ascii_with_lists.ply"), o);
  RBFKNN_CHECK(!o->GetError() && out->GetNumberOfPoints() == 5);
  RBFKNN_CHECK(out->GetPoint(2)[0] == -0.0645f && out->GetPoint(4)[2] == 0.0424662f);
  RBFKNN_CHECK(out->GetPointData()->GetNumberOfArrays() == 0);
  return EXIT_SUCCESS;
}

/// PCL's fuzz seeds: colours, scalar properties beside lists of floats, a camera element;
/// one without x y z is refused.
int Pcl(vtkTest::ErrorObserver* o)
{
  auto mesh = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("pcl_ascii_mesh.ply"), o);
  RBFKNN_CHECK(!o->GetError() && mesh->GetNumberOfPoints() == 4);
  vtkDataArray* rgb = mesh->GetPointData()->GetScalars();
  RBFKNN_CHECK(rgb && std::string(rgb->GetName()) == "RGB" && rgb->GetNumberOfComponents() == 3);
  const double colors[4][3] = { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 }, { 255, 255, 0 } };
  for (int i = 0; i < 4; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(rgb->GetComponent(i, c) == colors[i][c]);
    }
  }
  auto uv = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("pcl_ascii_texcoord_list.ply"), o);
  RBFKNN_CHECK(!o->GetError() && uv->GetNumberOfPoints() == 4);
  vtkDataArray* s = uv->GetPointData()->GetArray("s");
  vtkDataArray* t = uv->GetPointData()->GetArray("t");
  RBFKNN_CHECK(
    s && t && s->GetDataType() == VTK_FLOAT && uv->GetPointData()->GetNumberOfArrays() == 2);
  RBFKNN_CHECK(s->GetComponent(1, 0) == 1 && t->GetComponent(1, 0) == 0);
  RBFKNN_CHECK(s->GetComponent(2, 0) == 1 && t->GetComponent(3, 0) == 1);
  auto camera = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("pcl_ascii_camera_range_grid.ply"), o);
  RBFKNN_CHECK(!o->GetError() && camera->GetNumberOfPoints() == 2);
  RBFKNN_CHECK(camera->GetPoint(1)[0] == 1 && camera->GetPoint(1)[1] == 1);
  auto typed = rbfknn_test::ReadPLY(rbfknn_test::PLYPath("pcl_ascii_typed_properties.ply"), o);
  RBFKNN_CHECK(o->GetError() && typed->GetNumberOfPoints() == 0);
  RBFKNN_CHECK(o->GetErrorMessage().find("no x, y and z") != std::string::npos);
  return EXIT_SUCCESS;
}

/// Colours and normals that VTK's vtkPLYWriter wrote: RGB, the active scalars.
int ColorsFromVTK(vtkTest::ErrorObserver* o)
{
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetName("Colors");
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  for (int i = 0; i < 20; ++i)
  {
    points->InsertNextPoint(i, 0.5 * i, -0.25 * i);
    rgb->InsertNextTuple3(i * 10, 255 - i, i * 3 % 256);
    normals->InsertNextTuple3(0, i % 2, 1 - i % 2);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->SetScalars(rgb);
  cloud->GetPointData()->SetNormals(normals);
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNPLYReadOthers-vtk.ply";
  vtkNew<vtkPLYWriter> writer;
  writer->SetInputData(cloud);
  writer->SetFileName(path.c_str());
  writer->SetArrayName("Colors");
  writer->SetFileTypeToBinary();
  writer->Write();
  auto out = rbfknn_test::ReadPLY(path, o);
  RBFKNN_CHECK(!o->GetError() && out->GetNumberOfPoints() == 20);
  vtkDataArray* colors = out->GetPointData()->GetScalars();
  RBFKNN_CHECK(colors && std::string(colors->GetName()) == "RGB");
  RBFKNN_CHECK(colors->GetDataType() == VTK_UNSIGNED_CHAR);
  for (vtkIdType i = 0; i < 20; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(colors->GetComponent(i, c) == rgb->GetComponent(i, c));
      RBFKNN_CHECK(
        out->GetPointData()->GetNormals()->GetComponent(i, c) == normals->GetComponent(i, c));
      RBFKNN_CHECK(out->GetPoint(i)[c] == points->GetPoint(i)[c]);
    }
  }
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNPLYReadOthers(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  int failed = 0;
  // Not happly's little-endian and ASCII files: Debian's vtkPLYReader crashes on them (it
  // makes the faces, read first, of points it has not read yet).
  for (const char* name :
    { "happly_platonic_shelf_big_endian.ply", "rply_input.ply", "tinyply_icosahedron.ply",
      "tinyply_icosahedron_ascii.ply", "trimesh_points_ascii_with_lists.ply" })
  {
    o->Clear();
    failed += SameAsVTK(name, o) != EXIT_SUCCESS;
  }
  o->Clear();
  failed += Happly(o) != EXIT_SUCCESS;
  o->Clear();
  failed += Rply(o) != EXIT_SUCCESS;
  o->Clear();
  failed += Trimesh(o) != EXIT_SUCCESS;
  // CanReadFile: the first line `ply` only.
  vtkNew<vtkRBFKNNPLYReader> probe;
  if (!probe->CanReadFile(rbfknn_test::PLYPath("rply_input.ply").c_str()) ||
    probe->CanReadFile(rbfknn_test::PLYPath("README.md").c_str()) ||
    probe->CanReadFile(rbfknn_test::PLYPath("no-such-file.ply").c_str()))
  {
    std::fprintf(stderr, "CanReadFile\n");
    ++failed;
  }
  o->Clear();
  failed += Pcl(o) != EXIT_SUCCESS;
  o->Clear();
  failed += ColorsFromVTK(o) != EXIT_SUCCESS;
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
