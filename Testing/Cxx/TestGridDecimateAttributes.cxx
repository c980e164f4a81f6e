// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Point-data reduction, checked by hand on a tiny cloud: the mean of a float array,
// the re-normalized mean of the normals, the most frequent label (ties to the
// smallest), the rounded mean of an RGB colour, the nearest point's string.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int TestGridDecimateAttributes(int, char*[])
{
  using rbfknn_test::Point;
  // Two clusters at the ends of a segment; a 1 x 1 x 1 grid over a line has nodes at
  // x = 0 and x = 1 only, and a fixed radius 0.2 makes each cluster one support set.
  // Cluster A (x near 0): ids 0-3; cluster B (x near 1): ids 4-6.
  const std::vector<Point> pts{ { 0.0, 0, 0 }, { 0.05, 0, 0 }, { 0.1, 0, 0 }, { 0.15, 0, 0 },
    { 0.9, 0, 0 }, { 0.95, 0, 0 }, { 1.0, 0, 0 } };
  auto cloud = rbfknn_test::MakeCloud(pts);

  vtkNew<vtkDoubleArray> temperature;
  temperature->SetName("Temperature");
  for (double t : { 1.0, 2.0, 3.0, 10.0, -1.0, -2.0, 0.5 })
  {
    temperature->InsertNextValue(t);
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  const float n[7][3] = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 1, 0 }, { 0, 1, 0 }, { 1, 0, 0 },
    { -1, 0, 0 }, { 0, 0, 0 } };
  for (const auto& v : n)
  {
    normals->InsertNextTuple(v);
  }
  vtkNew<vtkIntArray> label;
  label->SetName("Classification");
  for (int l : { 7, 3, 7, 3, 2, 5, 5 }) // A: 3 and 7 twice each (tie -> 3); B: 5
  {
    label->InsertNextValue(l);
  }
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  const unsigned char c[7][3] = { { 255, 0, 10 }, { 254, 0, 10 }, { 0, 0, 11 }, { 0, 1, 11 },
    { 10, 20, 30 }, { 11, 20, 30 }, { 11, 21, 31 } };
  for (const auto& v : c)
  {
    rgb->InsertNextTypedTuple(v);
  }
  vtkNew<vtkStringArray> names;
  names->SetName("Name");
  for (const char* s : { "a0", "a1", "a2", "a3", "b4", "b5", "b6" })
  {
    names->InsertNextValue(s);
  }
  cloud->GetPointData()->AddArray(temperature);
  cloud->GetPointData()->SetNormals(normals);
  cloud->GetPointData()->AddArray(label);
  cloud->GetPointData()->SetScalars(rgb);
  cloud->GetPointData()->AddArray(names);

  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(1, 1, 1);
  filter->SetRadius(0.2);
  auto out = rbfknn_test::Run(filter, cloud);
  RBFKNN_CHECK(out->GetNumberOfPoints() == 2);
  vtkPointData* pd = out->GetPointData();

  auto* t = vtkDoubleArray::SafeDownCast(pd->GetArray("Temperature"));
  RBFKNN_CHECK(t && t->GetValue(0) == 4.0 && t->GetValue(1) == (-1.0 - 2.0 + 0.5) / 3.0);

  auto* nn = vtkFloatArray::SafeDownCast(pd->GetNormals());
  RBFKNN_CHECK(nn && std::string(nn->GetName()) == "Normals");
  const float s = static_cast<float>(1.0 / std::sqrt(2.0));
  RBFKNN_CHECK(std::abs(nn->GetComponent(0, 0)) < 1e-7 &&
    std::abs(nn->GetComponent(0, 1) - s) < 1e-6 && std::abs(nn->GetComponent(0, 2) - s) < 1e-6);
  RBFKNN_CHECK(nn->GetComponent(1, 0) == 0 && nn->GetComponent(1, 1) == 0 &&
    nn->GetComponent(1, 2) == 0); // opposite normals cancel: zero stays zero

  auto* l = vtkIntArray::SafeDownCast(pd->GetArray("Classification"));
  RBFKNN_CHECK(l && l->GetValue(0) == 3 && l->GetValue(1) == 5);

  auto* col = vtkUnsignedCharArray::SafeDownCast(pd->GetScalars());
  RBFKNN_CHECK(col && std::string(col->GetName()) == "RGB");
  // A: (509/4, 1/4, 42/4) = (127.25, 0.25, 10.5) -> (127, 0, 11); B: (32/3, 61/3, 91/3)
  const int expected[2][3] = { { 127, 0, 11 }, { 11, 20, 30 } };
  for (int o = 0; o < 2; ++o)
  {
    for (int a = 0; a < 3; ++a)
    {
      RBFKNN_CHECK(col->GetTypedComponent(o, a) == expected[o][a]);
    }
  }

  // The nearest support point of node x = 0 is id 0, of node x = 1 is id 6.
  auto* nm = vtkStringArray::SafeDownCast(pd->GetAbstractArray("Name"));
  RBFKNN_CHECK(nm && nm->GetValue(0) == "a0" && nm->GetValue(1) == "b6");

  auto* support = vtkIntArray::SafeDownCast(pd->GetArray("SupportCount"));
  RBFKNN_CHECK(support && support->GetValue(0) == 4 && support->GetValue(1) == 3);
  // Points skipped for a NaN coordinate take their attributes with them: a cloud with
  // NaN points decimates exactly like the same cloud without them.
  {
    auto sphere = rbfknn_test::NoisySphere(3000, 1.0, 0.02, 131);
    std::vector<Point> withNaN;
    vtkNew<vtkDoubleArray> valueWith, valueWithout;
    valueWith->SetName("Value");
    valueWithout->SetName("Value");
    for (size_t i = 0; i < sphere.size(); ++i)
    {
      if (i % 97 == 5)
      {
        withNaN.push_back({ std::nan(""), 0.0, 0.0 });
        valueWith->InsertNextValue(1e9);
      }
      withNaN.push_back(sphere[i]);
      valueWith->InsertNextValue(sphere[i][0] * 10.0 + static_cast<double>(i));
      valueWithout->InsertNextValue(sphere[i][0] * 10.0 + static_cast<double>(i));
    }
    auto a = rbfknn_test::MakeCloud(withNaN);
    a->GetPointData()->AddArray(valueWith);
    auto b = rbfknn_test::MakeCloud(sphere);
    b->GetPointData()->AddArray(valueWithout);
    vtkNew<vtkGridDecimatePoints> grid;
    grid->SetGridResolution(12, 12, 12);
    grid->SetGlobalWarningDisplay(0);
    auto outA = rbfknn_test::Run(grid, a);
    auto outB = rbfknn_test::Run(grid, b);
    auto* va = vtkDoubleArray::SafeDownCast(outA->GetPointData()->GetArray("Value"));
    auto* vb = vtkDoubleArray::SafeDownCast(outB->GetPointData()->GetArray("Value"));
    RBFKNN_CHECK(va && vb && va->GetNumberOfValues() == vb->GetNumberOfValues());
    RBFKNN_CHECK(rbfknn_test::GetPoints(outA) == rbfknn_test::GetPoints(outB));
    for (vtkIdType i = 0; i < va->GetNumberOfValues(); ++i)
    {
      RBFKNN_CHECK(va->GetValue(i) == vb->GetValue(i));
    }
    std::printf("with and without NaN points: %lld identical points and values\n",
      static_cast<long long>(va->GetNumberOfValues()));
  }

  std::printf("mean %g, normal (%g %g %g), label %d, colour (%d %d %d), name %s\n", t->GetValue(0),
    nn->GetComponent(0, 0), nn->GetComponent(0, 1), nn->GetComponent(0, 2), l->GetValue(0),
    col->GetTypedComponent(0, 0), col->GetTypedComponent(0, 1), col->GetTypedComponent(0, 2),
    nm->GetValue(0).c_str());
  return EXIT_SUCCESS;
}
