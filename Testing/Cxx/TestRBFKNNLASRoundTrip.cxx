// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Write -> read round trips. A cloud with every array the reader makes, written as LAS 1.2
// (format 3) and LAS 1.4 (format 8), reads back with the same arrays and values (within
// each version's field widths) and the points within half the chosen scale; the scale follows
// the documented rule; without colour or time the formats are 0 and 6; unsigned char RGB is
// scaled to 16 bits. A PDAL file read, written and read again keeps its points and arrays.
#include "vtkRBFKNNLASWriter.h"

#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
const char* const Standard[] = { "Intensity", "ReturnNumber", "NumberOfReturns",
  "ScanDirectionFlag", "EdgeOfFlightLine", "Classification", "ClassificationFlags",
  "ScannerChannel", "ScanAngle", "UserData", "PointSourceId", "GpsTime", "RGB", "NIR" };

/// A named array of `components` doubles made by `f(i, c)` (stored as int unless `real`).
template <typename F>
void AddArray(vtkPointSet* cloud, const char* name, int components, bool real, F&& f)
{
  vtkSmartPointer<vtkDataArray> array;
  if (real)
  {
    array = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkIntArray>::New();
  }
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      array->SetComponent(i, c, f(i, c));
    }
  }
  cloud->GetPointData()->AddArray(array);
}

/// A scan-like cloud 4.6e6 m from the origin, every LAS dimension as an array.
vtkSmartPointer<vtkPolyData> MakeScan(int n)
{
  auto pts = rbfknn_test::UniformBox(n, 0.0, 250.0, 7);
  for (auto& p : pts)
  {
    p[0] += 470000.0;
    p[1] += 4602000.0;
  }
  auto cloud = rbfknn_test::MakeCloud(pts);
  AddArray(cloud, "Intensity", 1, false, [](vtkIdType i, int) { return (i * 37) % 65536; });
  AddArray(cloud, "ReturnNumber", 1, false, [](vtkIdType i, int) { return 1 + i % 5; });
  AddArray(cloud, "NumberOfReturns", 1, false, [](vtkIdType i, int) { return 5 + i % 3; });
  AddArray(cloud, "ScanDirectionFlag", 1, false, [](vtkIdType i, int) { return i % 2; });
  AddArray(cloud, "EdgeOfFlightLine", 1, false, [](vtkIdType i, int) { return (i / 2) % 2; });
  AddArray(cloud, "Classification", 1, false, [](vtkIdType i, int) { return i % 32; });
  AddArray(cloud, "ClassificationFlags", 1, false, [](vtkIdType i, int) { return i % 8; });
  AddArray(cloud, "ScannerChannel", 1, false, [](vtkIdType i, int) { return i % 4; });
  AddArray(cloud, "ScanAngle", 1, true, [](vtkIdType i, int) { return -90.0 + i % 181; });
  AddArray(cloud, "UserData", 1, false, [](vtkIdType i, int) { return (i * 7) % 256; });
  AddArray(cloud, "PointSourceId", 1, false, [](vtkIdType i, int) { return (i * 11) % 65536; });
  AddArray(cloud, "GpsTime", 1, true, [](vtkIdType i, int) { return 1.2e9 + 0.000125 * i; });
  AddArray(cloud, "RGB", 3, false, [](vtkIdType i, int c) { return (i * 257 + c * 1000) % 65536; });
  AddArray(cloud, "NIR", 1, false, [](vtkIdType i, int) { return (i * 13) % 65536; });
  return cloud;
}

/// Write `input` to `name` as `version`; the writer, for its written format and scale.
vtkSmartPointer<vtkRBFKNNLASWriter> Write(
  vtkDataObject* input, const std::string& name, int version)
{
  auto writer = vtkSmartPointer<vtkRBFKNNLASWriter>::New();
  writer->SetInputData(input);
  writer->SetFileName(rbfknn_test::TempFile(name).c_str());
  writer->SetFileVersion(version);
  writer->Write();
  return writer;
}

/// Every value of array `name` within `tolerance` in both.
bool SameArray(vtkPolyData* a, vtkPolyData* b, const char* name, double tolerance = 1e-4)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples() ||
    x->GetNumberOfComponents() != y->GetNumberOfComponents())
  {
    std::fprintf(stderr, "array %s differs in shape or presence\n", name);
    return false;
  }
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < x->GetNumberOfComponents(); ++c)
    {
      if (std::abs(x->GetComponent(i, c) - y->GetComponent(i, c)) > tolerance)
      {
        std::fprintf(stderr, "array %s tuple %lld: %g != %g\n", name, static_cast<long long>(i),
          x->GetComponent(i, c), y->GetComponent(i, c));
        return false;
      }
    }
  }
  return true;
}
} // namespace

int TestRBFKNNLASRoundTrip(int, char*[])
{
  auto scan = MakeScan(2000);
  for (int version : { vtkRBFKNNLASWriter::LAS_1_2, vtkRBFKNNLASWriter::LAS_1_4 })
  {
    const bool v14 = version == vtkRBFKNNLASWriter::LAS_1_4;
    const std::string name = v14 ? "roundtrip-1.4.las" : "roundtrip-1.2.las";
    auto writer = Write(scan, name, version);
    RBFKNN_CHECK(writer->GetErrorCode() == 0);
    RBFKNN_CHECK(writer->GetWrittenPointFormat() == (v14 ? 8 : 3));
    // The extent is 250 m: the scale is 1e-6 (250 / 1e-6 <= 1e9), the offset the minimum.
    const double scale = writer->GetWrittenScale()[0];
    RBFKNN_CHECK(std::abs(scale - 1e-6) < 1e-18);
    double bounds[6];
    scan->GetBounds(bounds);
    RBFKNN_CHECK(writer->GetWrittenOffset()[0] == bounds[0]);
    auto read = rbfknn_test::ReadLAS(rbfknn_test::TempFile(name));
    RBFKNN_CHECK(!read.Error && !read.Warning);
    RBFKNN_CHECK(read.Reader->GetVersionMinor() == (v14 ? 4 : 2));
    vtkPolyData* back = read.Output;
    RBFKNN_CHECK(back->GetNumberOfPoints() == 2000 && back->GetNumberOfVerts() == 2000);
    const double error =
      rbfknn_test::MaxDifference(rbfknn_test::GetPoints(scan), rbfknn_test::GetPoints(back));
    std::printf("LAS 1.%d format %d: scale %g, largest point error %g\n", v14 ? 4 : 2,
      writer->GetWrittenPointFormat(), scale, error);
    RBFKNN_CHECK(error <= 0.5 * scale + 1e-9);
    for (const char* array : Standard)
    {
      const std::string dimension = array;
      if (!v14 && (dimension == "ScannerChannel" || dimension == "NIR"))
      {
        RBFKNN_CHECK(back->GetPointData()->GetArray(array) == nullptr);
        continue;
      }
      // LAS 1.4 stores the scan angle in steps of 0.006 degrees.
      RBFKNN_CHECK(SameArray(scan, back, array, dimension == "ScanAngle" && v14 ? 0.003 : 1e-4));
    }
  }

  // Field widths: 1.2 clamps ReturnNumber to 7 and Classification to 31; ScanAngle in 1.4
  // keeps steps of 0.006 degrees.
  {
    auto cloud = rbfknn_test::MakeCloud({ { 0, 0, 0 }, { 1, 2, 3 } });
    AddArray(cloud, "ReturnNumber", 1, false, [](vtkIdType, int) { return 12; });
    AddArray(cloud, "Classification", 1, false, [](vtkIdType, int) { return 200; });
    AddArray(cloud, "ScanAngle", 1, true, [](vtkIdType i, int) { return i ? 12.3456 : -200.0; });
    Write(cloud, "widths-1.2.las", vtkRBFKNNLASWriter::LAS_1_2);
    Write(cloud, "widths-1.4.las", vtkRBFKNNLASWriter::LAS_1_4);
    auto v12 = rbfknn_test::ReadLAS(rbfknn_test::TempFile("widths-1.2.las"));
    auto v14 = rbfknn_test::ReadLAS(rbfknn_test::TempFile("widths-1.4.las"));
    RBFKNN_CHECK(v12.Reader->GetPointDataFormat() == 0 && v14.Reader->GetPointDataFormat() == 6);
    RBFKNN_CHECK(rbfknn_test::Value(v12.Output, "ReturnNumber", 0) == 7);
    RBFKNN_CHECK(rbfknn_test::Value(v14.Output, "ReturnNumber", 0) == 12);
    RBFKNN_CHECK(rbfknn_test::Value(v12.Output, "Classification", 0) == 31);
    RBFKNN_CHECK(rbfknn_test::Value(v14.Output, "Classification", 0) == 200);
    RBFKNN_CHECK(rbfknn_test::Value(v12.Output, "ScanAngle", 0) == -90);
    RBFKNN_CHECK(rbfknn_test::Value(v12.Output, "ScanAngle", 1) == 12);
    RBFKNN_CHECK(std::abs(rbfknn_test::Value(v14.Output, "ScanAngle", 0) + 180.0) < 1e-4);
    RBFKNN_CHECK(std::abs(rbfknn_test::Value(v14.Output, "ScanAngle", 1) - 12.348) < 1e-4);
    // The extent 3: the scale is 1e-8.
    double p[3];
    v14.Output->GetPoint(1, p);
    RBFKNN_CHECK(
      std::abs(p[0] - 1) < 1e-8 && std::abs(p[1] - 2) < 1e-8 && std::abs(p[2] - 3) < 1e-8);
  }

  // 8-bit colour, as PLY and most VTK sources carry it, is scaled to 16 bits; an
  // unstructured grid is a point set too.
  {
    vtkNew<vtkUnstructuredGrid> grid;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(1.0, 1.0, 1.0);
    grid->SetPoints(points);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("RGB");
    rgb->SetNumberOfComponents(3);
    rgb->InsertNextTuple3(255, 128, 0);
    grid->GetPointData()->AddArray(rgb);
    auto writer = Write(grid, "uchar-rgb.las", vtkRBFKNNLASWriter::LAS_1_2);
    RBFKNN_CHECK(writer->GetWrittenPointFormat() == 2 && writer->GetWrittenScale()[0] == 0.001);
    auto read = rbfknn_test::ReadLAS(rbfknn_test::TempFile("uchar-rgb.las"));
    RBFKNN_CHECK(rbfknn_test::Value(read.Output, "RGB", 0, 0) == 65535);
    RBFKNN_CHECK(rbfknn_test::Value(read.Output, "RGB", 0, 1) == 128 * 257);
    RBFKNN_CHECK(rbfknn_test::Value(read.Output, "ReturnNumber", 0) == 1);
    double p[3];
    read.Output->GetPoint(0, p);
    RBFKNN_CHECK(p[0] == 1.0 && p[1] == 1.0 && p[2] == 1.0);
  }

  // PDAL's 1.2-with-color.las (format 3) through the writer, both versions: the same
  // points (the writer's scale is finer than the file's 0.01) and arrays.
  auto original = rbfknn_test::ReadLAS(rbfknn_test::LASData("1.2-with-color.las"));
  for (int version : { vtkRBFKNNLASWriter::LAS_1_2, vtkRBFKNNLASWriter::LAS_1_4 })
  {
    auto writer = Write(original.Output, "pdal-again.las", version);
    auto again = rbfknn_test::ReadLAS(rbfknn_test::TempFile("pdal-again.las"));
    RBFKNN_CHECK(!again.Error && again.Output->GetNumberOfPoints() == 1065);
    RBFKNN_CHECK(rbfknn_test::MaxDifference(rbfknn_test::GetPoints(original.Output),
                   rbfknn_test::GetPoints(again.Output)) <= 0.5 * writer->GetWrittenScale()[0]);
    for (const char* array : { "Intensity", "ReturnNumber", "NumberOfReturns", "Classification",
           "ScanAngle", "UserData", "PointSourceId", "GpsTime", "RGB" })
    {
      const bool steps =
        std::string(array) == "ScanAngle" && version == vtkRBFKNNLASWriter::LAS_1_4;
      RBFKNN_CHECK(SameArray(original.Output, again.Output, array, steps ? 0.003 : 1e-4));
    }
  }
  std::printf("round trips: LAS 1.2 format 3, LAS 1.4 format 8, field widths, 8-bit colour, "
              "PDAL's 1.2-with-color.las\n");
  return EXIT_SUCCESS;
}
