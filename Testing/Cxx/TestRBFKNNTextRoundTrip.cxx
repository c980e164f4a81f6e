// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNTextWriter then vtkRBFKNNTextReader, as CSV and as XYZ: the same points to the
// bit, the same array names and values, and the same types where the text tells them
// (float and double by the values, unsigned char colours); names that would clash (in
// any case), break a line or be joined as components (v_0 v_1) are changed, arrays that
// are not numeric left out with a warning.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestText.h"

#include "vtkRBFKNNTextWriter.h"

#include "vtkDoubleArray.h"
#include "vtkStringArray.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace
{
using rbfknn_test::HasArray;

vtkSmartPointer<vtkPolyData> MakeInput(bool doublePoints)
{
  const int n = 200;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<rbfknn_test::Point> pts(n);
  for (auto& p : pts)
  {
    p = { u(random), u(random), u(random) };
    if (doublePoints)
    {
      p = { 289814.0 + p[0], 4320978.0 + p[1], 170.0 + p[2] }; // UTM: float cannot keep them
    }
  }
  auto cloud = rbfknn_test::MakeCloud(pts, !doublePoints);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  vtkNew<vtkDoubleArray> velocity; // values only double keeps
  velocity->SetName("my velocity");
  velocity->SetNumberOfComponents(2);
  vtkNew<vtkIntArray> x; // a name the points take, in the reader's eyes
  x->SetName("X");
  vtkNew<vtkFloatArray> v0; // two arrays the reader would join into one
  v0->SetName("v_0");
  vtkNew<vtkFloatArray> v1;
  v1->SetName("v_1");
  vtkNew<vtkFloatArray> utf8;
  utf8->SetName("Temp\xC3\xA9rature");
  vtkNew<vtkStringArray> text;
  text->SetName("Label");
  for (int i = 0; i < n; ++i)
  {
    const double a = u(random), b = u(random);
    const float v[3] = { static_cast<float>(a), static_cast<float>(b), 0.5f };
    normals->InsertNextTuple(v);
    rgb->InsertNextTuple3(i % 256, (3 * i) % 256, 255 - i % 256);
    intensity->InsertNextValue(static_cast<float>(u(random) * 1000));
    velocity->InsertNextTuple2(a / 3.0, b / 7.0);
    x->InsertNextValue(i - 100);
    v0->InsertNextValue(i * 0.25f);
    v1->InsertNextValue(i * 0.5f);
    utf8->InsertNextValue(20.5f);
    text->InsertNextValue("point");
  }
  vtkPointData* pd = cloud->GetPointData();
  pd->SetNormals(normals);
  pd->SetScalars(rgb);
  pd->AddArray(intensity);
  pd->AddArray(velocity);
  pd->AddArray(x);
  pd->AddArray(v0);
  pd->AddArray(v1);
  pd->AddArray(utf8);
  pd->AddArray(text);
  return cloud;
}

bool SameValues(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      if (a->GetComponent(i, c) != b->GetComponent(i, c))
      {
        return false;
      }
    }
  }
  return true;
}

std::string FirstLine(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

int RoundTrip(bool doublePoints, const char* name, int separator, const char* header)
{
  auto input = MakeInput(doublePoints);
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNTextRoundTrip-" + name;
  vtkNew<vtkTest::ErrorObserver> o;
  vtkNew<vtkRBFKNNTextWriter> writer;
  writer->SetInputData(input);
  writer->SetFileName(path.c_str());
  writer->SetSeparator(separator);
  writer->AddObserver(vtkCommand::WarningEvent, o);
  RBFKNN_CHECK(writer->Write() == 1);
  RBFKNN_CHECK(o->GetWarning() && o->GetWarningMessage().find("Label") != std::string::npos);
  std::printf("%s: %s\n", name, FirstLine(path).c_str());
  RBFKNN_CHECK(FirstLine(path) == header);
  o->Clear();
  auto out = rbfknn_test::ReadText(path, o);
  RBFKNN_CHECK(!o->GetError() && !o->GetWarning());
  RBFKNN_CHECK(out->GetNumberOfPoints() == input->GetNumberOfPoints());
  RBFKNN_CHECK(out->GetPoints()->GetDataType() == input->GetPoints()->GetDataType());
  RBFKNN_CHECK(SameValues(out->GetPoints()->GetData(), input->GetPoints()->GetData()));
  vtkPointData* pd = out->GetPointData();
  RBFKNN_CHECK(pd->GetNumberOfArrays() == 8);
  RBFKNN_CHECK(HasArray(out, "Normals", 3, VTK_FLOAT) && pd->GetNormals());
  RBFKNN_CHECK(HasArray(out, "RGB", 3, VTK_UNSIGNED_CHAR) && pd->GetScalars());
  RBFKNN_CHECK(HasArray(out, "Intensity", 1, VTK_FLOAT));
  RBFKNN_CHECK(HasArray(out, "my_velocity", 2, VTK_DOUBLE));
  RBFKNN_CHECK(HasArray(out, "X-2", 1, VTK_FLOAT)); // integers come back as float
  RBFKNN_CHECK(HasArray(out, "v_0_", 1, VTK_FLOAT) && HasArray(out, "v_1_", 1, VTK_FLOAT));
  RBFKNN_CHECK(HasArray(out, "Temp\xC3\xA9rature", 1, VTK_FLOAT));
  vtkPointData* in = input->GetPointData();
  for (const char* array : { "Normals", "RGB", "Intensity" })
  {
    RBFKNN_CHECK(SameValues(pd->GetArray(array), in->GetArray(array)));
  }
  RBFKNN_CHECK(SameValues(pd->GetArray("my_velocity"), in->GetArray("my velocity")));
  RBFKNN_CHECK(SameValues(pd->GetArray("X-2"), in->GetArray("X")));
  RBFKNN_CHECK(SameValues(pd->GetArray("v_1_"), in->GetArray("v_1")));
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNTextRoundTrip(int, char*[])
{
  const char* header = "x,y,z,nx,ny,nz,r,g,b,Intensity,my_velocity_0,my_velocity_1,X-2,v_0_,"
                       "v_1_,Temp\xC3\xA9rature";
  std::string spaced = header;
  for (char& c : spaced)
  {
    c = c == ',' ? ' ' : c;
  }
  if (RoundTrip(false, "float.csv", vtkRBFKNNTextWriter::BY_EXTENSION, header) ||
    RoundTrip(true, "double.CSV", vtkRBFKNNTextWriter::BY_EXTENSION, header) ||
    RoundTrip(false, "float.xyz", vtkRBFKNNTextWriter::BY_EXTENSION, spaced.c_str()) ||
    RoundTrip(true, "double.txt", vtkRBFKNNTextWriter::COMMA, header) ||
    RoundTrip(false, "float-space.csv", vtkRBFKNNTextWriter::SPACE, spaced.c_str()))
  {
    return EXIT_FAILURE;
  }
  // The writer's errors: no file name, a file that cannot be opened.
  vtkNew<vtkTest::ErrorObserver> o;
  vtkNew<vtkRBFKNNTextWriter> writer;
  writer->SetInputData(MakeInput(false));
  writer->AddObserver(vtkCommand::ErrorEvent, o);
  RBFKNN_CHECK(writer->Write() == 0 && o->GetError());
  o->Clear();
  writer->SetFileName((std::string(RBFKNN_TEST_TEMP_DIR) + "/no/such/folder/x.csv").c_str());
  RBFKNN_CHECK(writer->Write() == 0 && o->GetError());
  RBFKNN_CHECK(o->GetErrorMessage().find("cannot open") != std::string::npos);
  std::ostringstream print;
  writer->Print(print);
  RBFKNN_CHECK(print.str().find("Separator: ByExtension") != std::string::npos);
  std::printf("round trips through CSV and XYZ keep the points and arrays\n");
  return EXIT_SUCCESS;
}
