// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Small helpers the C++ tests share: deterministic clouds, running a filter,
 * comparing point sets, and a check macro that reports file and line.
 */
#ifndef rbfknnTestHelpers_h
#define rbfknnTestHelpers_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#define RBFKNN_CHECK(cond)                                                                         \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

namespace rbfknn_test
{
using Point = std::array<double, 3>;

/// A captured VTK error or warning without its "ERROR: In <file>, line <n>" header and
/// the object's address, one line: what a test prints (VTK's test functions fail a
/// test whose output holds "ERROR: ").
inline std::string MessageText(const std::string& message)
{
  std::istringstream lines(message);
  std::string line, text;
  while (std::getline(lines, line))
  {
    if (line.empty() || line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0)
    {
      continue;
    }
    const size_t colon = line.find("): ");
    if (line.rfind("vtk", 0) == 0 && colon != std::string::npos)
    {
      line = line.substr(0, line.find(" (")) + ": " + line.substr(colon + 3);
    }
    text += (text.empty() ? "" : " / ") + line;
  }
  return text;
}

/// A vtkPolyData holding `pts` (double, or float when `asFloat`) and one vertex per point.
inline vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<Point>& pts, bool asFloat = false)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(asFloat ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(pts.size()); ++i)
  {
    points->SetPoint(i, pts[i].data());
    verts->InsertNextCell(1, &i);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  return cloud;
}

/// The points of a data set, in double.
inline std::vector<Point> GetPoints(vtkPointSet* data)
{
  std::vector<Point> pts(data && data->GetPoints() ? data->GetNumberOfPoints() : 0);
  for (size_t i = 0; i < pts.size(); ++i)
  {
    data->GetPoint(static_cast<vtkIdType>(i), pts[i].data());
  }
  return pts;
}

/// `n` points on the unit sphere (radius `radius`, centre 0) with Gaussian noise `sigma`.
inline std::vector<Point> NoisySphere(int n, double radius, double sigma, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> pts(n);
  for (auto& p : pts)
  {
    double d[3] = { gauss(rng), gauss(rng), gauss(rng) };
    const double len = vtkMath::Norm(d);
    const double r = radius + sigma * gauss(rng);
    p = { r * d[0] / len, r * d[1] / len, r * d[2] / len };
  }
  return pts;
}

/// `n` points uniform in the box [lo, hi]^3.
inline std::vector<Point> UniformBox(int n, double lo, double hi, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Point> pts(n);
  for (auto& p : pts)
  {
    p = { u(rng), u(rng), u(rng) };
  }
  return pts;
}

/// Root mean square distance of `pts` to the unit sphere centred at 0.
inline double RmsToUnitSphere(const std::vector<Point>& pts)
{
  double sum = 0.0;
  for (const auto& p : pts)
  {
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0;
    sum += d * d;
  }
  return std::sqrt(sum / pts.size());
}

/// Squared distance between two points.
inline double Dist2(const Point& a, const Point& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

/// Largest coordinate difference between two equally long point lists, or +inf.
inline double MaxDifference(const std::vector<Point>& a, const std::vector<Point>& b)
{
  if (a.size() != b.size())
  {
    return HUGE_VAL;
  }
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
    }
  }
  return worst;
}

/// Every component of every point-data array of `data`, appended to `v` as doubles.
inline void AppendPointData(vtkPolyData* data, std::vector<double>& v)
{
  vtkPointData* pd = data->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        v.push_back(array->GetComponent(t, c));
      }
    }
  }
}

/// Point data of the kinds a scan carries, one array for each reduction policy of the
/// decimation: "Value" (float, x y), "Label" (int, id mod 5) and "RGB" (3 unsigned chars).
inline void AddAttributeArrays(vtkPolyData* cloud)
{
  vtkNew<vtkFloatArray> value;
  value->SetName("Value");
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    value->InsertNextValue(static_cast<float>(p[0] * p[1]));
    label->InsertNextValue(static_cast<int>(i % 5));
    rgb->InsertNextTuple3(i % 256, (7 * i) % 256, 3);
  }
  cloud->GetPointData()->AddArray(value);
  cloud->GetPointData()->AddArray(label);
  cloud->GetPointData()->AddArray(rgb);
}

/// The points of `out` (as doubles), then every component of every point-data array:
/// what two runs that must agree bit for bit are compared on (SameBits).
inline std::vector<double> Bits(vtkPolyData* out)
{
  std::vector<double> v;
  v.reserve(3 * static_cast<size_t>(out->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    v.insert(v.end(), p, p + 3);
  }
  AppendPointData(out, v);
  return v;
}

/// a and b hold the same doubles, bit for bit.
inline bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// Run `filter` on `input` and return its polydata output.
inline vtkSmartPointer<vtkPolyData> Run(vtkAlgorithm* filter, vtkDataObject* input)
{
  filter->SetInputDataObject(0, input);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutputDataObject(0));
  return out;
}

/// What a reader of the module makes of `path`, its errors and warnings (and its
/// executive's) going to `observer`.
template <typename Reader>
vtkSmartPointer<vtkPolyData> ReadObserved(const std::string& path, vtkCommand* observer)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->AddObserver(vtkCommand::WarningEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}

/// `bytes` written to the file `<test>-<name>` of the temporary folder; its path.
inline std::string WriteTemporary(
  const char* test, const std::string& name, const std::string& bytes)
{
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/" + test + "-" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

/// The floats 0, 1 .. n-1 as the bytes of this machine.
inline std::string FloatBytes(int n)
{
  std::string bytes;
  for (int i = 0; i < n; ++i)
  {
    const float value = static_cast<float>(i);
    bytes.append(reinterpret_cast<const char*>(&value), 4);
  }
  return bytes;
}

/// Reader refuses `path`: an error that names it and says `problem`, an empty output.
template <typename Reader>
int Refused(const std::string& path, const char* problem, vtkTest::ErrorObserver* observer)
{
  observer->Clear();
  auto out = ReadObserved<Reader>(path, observer);
  const std::string message = MessageText(observer->GetErrorMessage());
  std::printf("%s\n", message.substr(0, message.find(" / ")).c_str());
  RBFKNN_CHECK(observer->GetError());
  RBFKNN_CHECK(message.find(path) != std::string::npos);
  RBFKNN_CHECK(message.find(problem) != std::string::npos);
  RBFKNN_CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
  RBFKNN_CHECK(out->GetPointData()->GetNumberOfArrays() == 0);
  return EXIT_SUCCESS;
}
} // namespace rbfknn_test

#endif
