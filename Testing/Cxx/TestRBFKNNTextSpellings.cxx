// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNTextReader on every spelling of a text cloud it promises to read, each a small
// file written here: the separators, the header spellings and their column names, the
// header-less layouts by column count and value range, PTS count lines, CRLF, comments,
// and the precision of the points.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestText.h"

#include "vtkPoints.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
struct Array
{
  const char* Name;
  int Components;
  int Type;
};

struct Case
{
  const char* Name;
  const char* Text;
  vtkIdType Points;
  int PointType;
  std::vector<Array> Arrays;
  bool Warns = false;
};

int Check(const Case& c, vtkTest::ErrorObserver* o)
{
  o->Clear();
  const std::string path = rbfknn_test::WriteTemporary("TestRBFKNNTextSpellings", c.Name, c.Text);
  auto out = rbfknn_test::ReadText(path, o);
  std::printf("%-22s %lld points\n", c.Name, static_cast<long long>(out->GetNumberOfPoints()));
  RBFKNN_CHECK(!o->GetError());
  RBFKNN_CHECK(o->GetWarning() == c.Warns);
  RBFKNN_CHECK(out->GetNumberOfPoints() == c.Points && out->GetNumberOfVerts() == c.Points);
  RBFKNN_CHECK(out->GetPoints()->GetDataType() == c.PointType);
  RBFKNN_CHECK(out->GetPointData()->GetNumberOfArrays() == static_cast<int>(c.Arrays.size()));
  for (const Array& a : c.Arrays)
  {
    if (!rbfknn_test::HasArray(out, a.Name, a.Components, a.Type))
    {
      std::fprintf(stderr, "%s: no array %s of %d components, type %d\n", c.Name, a.Name,
        a.Components, a.Type);
      return EXIT_FAILURE;
    }
  }
  double p[3];
  out->GetPoint(0, p);
  RBFKNN_CHECK(p[0] == 1.5 && p[1] == 2 && p[2] == 3);
  return EXIT_SUCCESS;
}

const int F = VTK_FLOAT;
const int D = VTK_DOUBLE;
const int U8 = VTK_UNSIGNED_CHAR;

/// Every case's first point is (1.5, 2, 3).
std::vector<Case> Cases()
{
  const Array normals{ "Normals", 3, F };
  const Array rgb{ "RGB", 3, U8 };
  const Array intensity{ "Intensity", 1, F };
  return {
    { "lower.csv", "x,y,z\n1.5,2,3\n4,5,6\n", 2, F, {} },
    { "upper-crlf.csv", "X,Y,Z\r\n1.5,2,3\r\n4,5,6\r\n", 2, F, {} },
    { "byte-order-mark.csv", "\xEF\xBB\xBFx,y,z\r\n1.5,2,3\r\n", 1, F, {} },
    { "cloudcompare.csv", "//X,Y,Z,R,G,B,Nx,Ny,Nz\n1.5,2,3,10,20,30,0,0,1\n4,5,6,255,0,7,1,0,0\n",
      2, F, { normals, rgb } },
    { "hash-header.xyz", "# x y z nx ny nz\n1.5 2 3 0 0 1\n4 5 6 0 1 0\n", 2, F, { normals } },
    { "quoted-semicolon.csv", "\"x\";\"y\";\"z\"\n1,5;2;3\n4;5,25;6\n", 2, F, {} },
    { "tabs.txt", "x\ty\tz\tintensity\n1.5\t2\t3\t7\n4\t5\t6\t8\n", 2, F, { intensity } },
    { "red-green-blue.csv", "X, Y, Z, Red, Green, Blue\n1.5, 2, 3, 1, 2, 3\n", 1, F, { rgb } },
    { "pcl-names.csv", "x,y,z,normal_x,normal_y,normal_z,scalar_Intensity\n1.5,2,3,0,0,1,9\n", 1, F,
      { normals, intensity } },
    { "short-names.xyz", "x y z i\n1.5 2 3 4\n", 1, F, { intensity } },
    { "rgba.xyz", "x y z r g b a\n1.5 2 3 1 2 3 255\n", 1, F, { { "RGBA", 4, U8 } } },
    { "rgb16.xyz", "x y z r g b\n1.5 2 3 1000 2 65535\n", 1, F,
      { { "RGB", 3, VTK_UNSIGNED_SHORT } } },
    { "components.csv", "x,y,z,v_0,v_1,v_2,label,Classification\n1.5,2,3,0.1,0.2,0.3,4,2\n", 1, F,
      { { "v", 3, F }, { "label", 1, F }, { "Classification", 1, F } } },
    { "bare3.xyz", "1.5 2 3\n4 5 6\n", 2, F, {} },
    { "bare4.xyz", "1.5 2 3 100\n", 1, F, { intensity } },
    { "bare6-normals.xyz", "1.5 2 3 0 0 -1\n4 5 6 0.6 0.8 0\n", 2, F, { normals } },
    { "bare6-rgb.xyz", "1.5 2 3 0 0 255\n4 5 6 10 20 30\n", 2, F, { rgb } },
    { "bare6-other.xyz", "1.5 2 3 0.5 7 300\n", 1, F,
      { { "column3", 1, F }, { "column4", 1, F }, { "column5", 1, F } } },
    { "bare5.xyz", "1.5 2 3 4 5\n", 1, F, { { "column3", 1, F }, { "column4", 1, F } } },
    { "leica.pts", "2\n1.5 2 3 -1000 1 2 3\n4 5 6 2047 4 5 6\n", 2, F, { intensity, rgb } },
    { "leica-no-count.pts", "1.5 2 3 -1000 1 2 3\n4 5 6 2047 4 5 6\n", 2, F, { intensity, rgb } },
    { "leica-scans.pts", "1\n1.5 2 3 5\n2\n4 5 6 5\n7 8 9 5\n", 3, F, { intensity } },
    { "count-lies.pts", "5\n1.5 2 3\n4 5 6\n", 2, F, {}, true },
    { "comments.xyz", "# made by hand\n// and so on\n\n  1.5 2 3  \n# mid-file\n4 5 6\n", 2, F,
      {} },
    { "trailing-comma.csv", "x,y,z,\n1.5,2,3,\n", 1, F, {} },
    { "utm.xyz", "1.5 2 3\n289814.15 4320978.61 170.76\n", 2, D, {} },
    { "exponents.xyz", "1.5e0 +2 3.0E+00\n-1e-3 nan inf\n", 2, F, {} },
  };
}
/// The text of the case `name`.
std::string TextOf(const char* name)
{
  for (const Case& c : Cases())
  {
    if (std::string(c.Name) == name)
    {
      return c.Text;
    }
  }
  return std::string();
}
} // namespace

int TestRBFKNNTextSpellings(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  for (const Case& c : Cases())
  {
    if (Check(c, o) != EXIT_SUCCESS)
    {
      std::fprintf(stderr, "case %s failed: %s\n", c.Name,
        rbfknn_test::MessageText(o->GetErrorMessage()).c_str());
      return EXIT_FAILURE;
    }
  }
  // The values, not only the shapes: the decimal comma, the colours, the normals.
  auto semi = rbfknn_test::ReadText(rbfknn_test::WriteTemporary("TestRBFKNNTextSpellings",
                                      "quoted-semicolon.csv", TextOf("quoted-semicolon.csv")),
    o);
  RBFKNN_CHECK(semi->GetPoint(1)[1] == 5.25);
  auto cc = rbfknn_test::ReadText(rbfknn_test::WriteTemporary("TestRBFKNNTextSpellings",
                                    "cloudcompare.csv", TextOf("cloudcompare.csv")),
    o);
  vtkDataArray* colors = cc->GetPointData()->GetScalars();
  vtkDataArray* normals = cc->GetPointData()->GetNormals();
  RBFKNN_CHECK(colors && colors->GetComponent(1, 0) == 255 && colors->GetComponent(1, 2) == 7);
  RBFKNN_CHECK(normals && normals->GetComponent(0, 2) == 1 && normals->GetComponent(1, 0) == 1);
  auto utm = rbfknn_test::ReadText(rbfknn_test::WriteTemporary("TestRBFKNNTextSpellings", "utm.xyz",
                                     "1 2 3\n289814.15 4320978.61 170.76\n"),
    o);
  RBFKNN_CHECK(utm->GetPoint(1)[0] == 289814.15 && utm->GetPoint(1)[1] == 4320978.61);
  std::printf("%zu spellings read\n", Cases().size());
  return EXIT_SUCCESS;
}
