// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// ComputeNormals and its orientation modes: the normals and curvature against a
// literal reference (brute-force NNSearch in the output cloud, vtkMath::Jacobi on its
// covariance) to 1e-12, in both mapping modes and as a pure estimator (0 iterations);
// exact planes and spheres; the sign rules of NONE and VIEWPOINT; CONSISTENT outward
// on spheres, per connected part; the fallback of undefined planes (lines, pairs,
// single points, equal points, isotropic neighbourhoods), never NaN; and the oriented
// normals through vtkGridDecimatePoints.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{
using rbfknn_test::Point;

/// The literal reference: NNSearch(x, k, r) over pts by brute force (ties by index).
std::vector<int> BruteNeighbors(const std::vector<Point>& pts, const Point& x, int k, double r)
{
  std::vector<std::pair<double, int>> within;
  for (int j = 0; j < static_cast<int>(pts.size()); ++j)
  {
    const double d2 = rbfknn_test::Dist2(pts[j], x);
    if (d2 <= r * r)
    {
      within.emplace_back(d2, j);
    }
  }
  std::sort(within.begin(), within.end());
  within.resize(std::min<size_t>(within.size(), k));
  std::vector<int> ids;
  for (const auto& w : within)
  {
    ids.push_back(w.second);
  }
  return ids;
}

/// The literal plane: vtkMath::Jacobi on the covariance of the members about their mean.
void ReferencePlane(
  const std::vector<Point>& pts, const std::vector<int>& members, double n[3], double& curvature)
{
  double mean[3] = { 0.0, 0.0, 0.0 };
  for (int j : members)
  {
    for (int a = 0; a < 3; ++a)
    {
      mean[a] += pts[j][a] / members.size();
    }
  }
  double c[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (int j : members)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        c[a][b] += (pts[j][a] - mean[a]) * (pts[j][b] - mean[b]);
      }
    }
  }
  double v[3][3], w[3];
  double* rows[3] = { c[0], c[1], c[2] };
  double* vectors[3] = { v[0], v[1], v[2] };
  vtkMath::Jacobi(rows, w, vectors); // decreasing eigenvalues, eigenvectors in columns
  for (int a = 0; a < 3; ++a)
  {
    n[a] = v[a][2];
  }
  curvature = w[2] / (w[0] + w[1] + w[2]);
}

vtkDataArray* Normals(vtkPolyData* out)
{
  return out->GetPointData()->GetNormals();
}

vtkSmartPointer<vtkPolyData> WithNormals(const std::vector<Point>& pts, int iterations,
  int orientation = vtkRBFKNNSmoothFilter::NONE, const Point& viewpoint = { 0, 0, 0 },
  int mapping = vtkRBFKNNSmoothFilter::TANGENT_PLANE, vtkRBFKNNSmoothFilter* configured = nullptr)
{
  vtkNew<vtkRBFKNNSmoothFilter> own;
  own->SetMappingModeToDistance(); // written for the paper's mapping
  vtkRBFKNNSmoothFilter* filter = configured ? configured : own.Get();
  filter->SetNumberOfIterations(iterations);
  filter->SetMappingMode(mapping);
  filter->ComputeNormalsOn();
  filter->SetNormalOrientationMode(orientation);
  filter->SetViewpoint(viewpoint[0], viewpoint[1], viewpoint[2]);
  return rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
}

/// Every normal is a finite unit vector, every curvature finite in [0, 1/3].
bool Sane(vtkPolyData* out)
{
  vtkDataArray* normals = Normals(out);
  vtkDataArray* curvature = out->GetPointData()->GetArray("Curvature");
  if (!normals || !curvature || normals->GetNumberOfTuples() != out->GetNumberOfPoints() ||
    curvature->GetNumberOfTuples() != out->GetNumberOfPoints() ||
    std::string(normals->GetName()) != "Normals")
  {
    return false;
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    const double c = curvature->GetTuple1(i);
    if (!(std::abs(vtkMath::Norm(n) - 1.0) < 1e-6) || !(c >= 0.0 && c <= 1.0 / 3.0 + 1e-7))
    {
      std::printf("point %lld: normal (%g, %g, %g), curvature %g\n", static_cast<long long>(i),
        n[0], n[1], n[2], c);
      return false;
    }
  }
  return true;
}

/// NONE's sign rule: the component of largest magnitude is positive.
bool SignRule(const double n[3])
{
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(n[a]) > std::abs(n[axis]))
    {
      axis = a;
    }
  }
  return n[axis] >= 0.0;
}

/// The filter's normals and curvature against the literal reference, on its output.
int CheckAgainstReference(vtkPolyData* out, int k, double radius, const char* what)
{
  const auto pts = rbfknn_test::GetPoints(out);
  vtkDataArray* normals = Normals(out);
  vtkDataArray* curvature = out->GetPointData()->GetArray("Curvature");
  RBFKNN_CHECK(normals && normals->GetDataType() == VTK_DOUBLE);
  double worst = 0.0, worstCurvature = 0.0;
  for (size_t i = 0; i < pts.size(); ++i)
  {
    double ref[3], refCurvature, n[3];
    const auto members = BruteNeighbors(pts, pts[i], k, radius);
    normals->GetTuple(static_cast<vtkIdType>(i), n);
    RBFKNN_CHECK(SignRule(n));
    if (members.size() < 3)
    {
      continue; // the fallback, checked in TestDegenerate
    }
    ReferencePlane(pts, members, ref, refCurvature);
    const double sign = vtkMath::Dot(n, ref) < 0.0 ? -1.0 : 1.0;
    for (int a = 0; a < 3; ++a)
    {
      worst = std::max(worst, std::abs(n[a] - sign * ref[a]));
    }
    worstCurvature = std::max(worstCurvature,
      std::abs(curvature->GetTuple1(static_cast<vtkIdType>(i)) - refCurvature) /
        std::max(refCurvature, 1e-3));
  }
  std::printf("%s: %zu normals, largest difference from the reference %.3g, curvature %.3g\n", what,
    pts.size(), worst, worstCurvature);
  RBFKNN_CHECK(worst <= 1e-12);
  RBFKNN_CHECK(worstCurvature <= 1e-6); // stored in float
  return EXIT_SUCCESS;
}

/// The fraction of normals n with n . (p - centre) > 0.
double Outward(vtkPolyData* out, const Point& centre)
{
  vtkDataArray* normals = Normals(out);
  vtkIdType good = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3], p[3];
    normals->GetTuple(i, n);
    out->GetPoint(i, p);
    const double d[3] = { p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] };
    good += vtkMath::Dot(n, d) > 0.0 ? 1 : 0;
  }
  return static_cast<double>(good) / std::max<vtkIdType>(out->GetNumberOfPoints(), 1);
}

/// The points of two spheres (centres 0 and (4, 0, 0)) whose normal is not a unit
/// vector pointing away from its sphere's centre.
vtkIdType NotOutwardOfTwoSpheres(vtkPolyData* out)
{
  vtkIdType wrong = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3], p[3];
    Normals(out)->GetTuple(i, n);
    out->GetPoint(i, p);
    const double centre = p[0] > 2.0 ? 4.0 : 0.0;
    const double d[3] = { p[0] - centre, p[1], p[2] };
    wrong += vtkMath::Dot(n, d) > 0.0 && std::abs(vtkMath::Norm(n) - 1.0) < 1e-6 ? 0 : 1;
  }
  return wrong;
}

int TestReference()
{
  auto pts = rbfknn_test::NoisySphere(3000, 1.0, 0.02, 401);
  auto halo = rbfknn_test::UniformBox(20, -3.0, 3.0, 402);
  pts.insert(pts.end(), halo.begin(), halo.end());
  for (int iterations : { 0, 2 })
  {
    for (int mapping : { vtkRBFKNNSmoothFilter::DISTANCE, vtkRBFKNNSmoothFilter::TANGENT_PLANE })
    {
      vtkNew<vtkRBFKNNSmoothFilter> filter;
      filter->SetMappingModeToDistance(); // written for the paper's mapping
      filter->SetRemoveOutliers(mapping == vtkRBFKNNSmoothFilter::DISTANCE);
      auto out =
        WithNormals(pts, iterations, vtkRBFKNNSmoothFilter::NONE, { 0, 0, 0 }, mapping, filter);
      RBFKNN_CHECK(Sane(out));
      char what[128];
      std::snprintf(what, sizeof(what), "%s, %d iteration(s), RemoveOutliers %d",
        filter->GetMappingModeAsString(), iterations, filter->GetRemoveOutliers() ? 1 : 0);
      RBFKNN_CHECK(CheckAgainstReference(out, 25, filter->GetComputedRadius(), what) == 0);
    }
  }
  // A smaller k, on a float cloud: float normals.
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfNeighbors(9);
  filter->SetKernelSize(3);
  filter->ComputeNormalsOn();
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts, true));
  RBFKNN_CHECK(Normals(out)->GetDataType() == VTK_FLOAT);
  RBFKNN_CHECK(Sane(out));
  return EXIT_SUCCESS;
}

int TestExactShapes()
{
  // A tilted plane patch: the exact normal, curvature 0, for every point.
  std::mt19937_64 rng(403);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u[3] = { 3.0, 1.0, -2.0 }, v[3] = { -1.0, 2.0, 0.5 };
  double normal[3];
  vtkMath::Cross(u, v, normal);
  vtkMath::Normalize(normal);
  std::vector<Point> plane(2000);
  for (auto& p : plane)
  {
    const double a = unit(rng), b = unit(rng);
    for (int c = 0; c < 3; ++c)
    {
      p[c] = 5.0 + a * u[c] + b * v[c];
    }
  }
  for (int iterations : { 0, 3 })
  {
    auto out = WithNormals(plane, iterations);
    RBFKNN_CHECK(Sane(out));
    double worst = 0.0, worstCurvature = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double n[3];
      Normals(out)->GetTuple(i, n);
      RBFKNN_CHECK(SignRule(n));
      const double sign = vtkMath::Dot(n, normal) < 0 ? -1.0 : 1.0;
      for (int a = 0; a < 3; ++a)
      {
        worst = std::max(worst, std::abs(n[a] - sign * normal[a]));
      }
      worstCurvature =
        std::max(worstCurvature, out->GetPointData()->GetArray("Curvature")->GetTuple1(i));
    }
    std::printf("plane, %d iterations: normal error %.3g, curvature up to %.3g\n", iterations,
      worst, worstCurvature);
    RBFKNN_CHECK(worst <= 1e-12 && worstCurvature <= 1e-12);
  }

  // An exact sphere: the reference to 1e-12, nearly radial; CONSISTENT outward on every
  // point; VIEWPOINT from the centre inward, from outside facing the viewpoint.
  const auto sphere = rbfknn_test::NoisySphere(4000, 2.0, 0.0, 404);
  auto none = WithNormals(sphere, 0);
  vtkNew<vtkRBFKNNSmoothFilter> probe;
  probe->SetMappingModeToDistance(); // written for the paper's mapping
  WithNormals(sphere, 0, vtkRBFKNNSmoothFilter::NONE, { 0, 0, 0 },
    vtkRBFKNNSmoothFilter::TANGENT_PLANE, probe);
  RBFKNN_CHECK(CheckAgainstReference(none, 25, probe->GetComputedRadius(), "exact sphere") == 0);
  double leastRadial = 1.0;
  for (vtkIdType i = 0; i < none->GetNumberOfPoints(); ++i)
  {
    double n[3], p[3];
    Normals(none)->GetTuple(i, n);
    none->GetPoint(i, p);
    leastRadial = std::min(leastRadial, std::abs(vtkMath::Dot(n, p)) / vtkMath::Norm(p));
  }
  std::printf("exact sphere: |n . radial| >= %.9f\n", leastRadial);
  RBFKNN_CHECK(leastRadial > 0.995); // within 6 degrees: a cap's plane, not the tangent
  for (int iterations : { 0, 2 })
  {
    auto consistent = WithNormals(sphere, iterations, vtkRBFKNNSmoothFilter::CONSISTENT);
    RBFKNN_CHECK(Sane(consistent));
    std::printf("exact sphere, %d iterations, CONSISTENT: %.4f%% outward\n", iterations,
      100.0 * Outward(consistent, { 0, 0, 0 }));
    RBFKNN_CHECK(Outward(consistent, { 0, 0, 0 }) == 1.0);
  }
  auto inward = WithNormals(sphere, 0, vtkRBFKNNSmoothFilter::VIEWPOINT, { 0, 0, 0 });
  RBFKNN_CHECK(Outward(inward, { 0, 0, 0 }) == 0.0);
  const Point eye = { 7.0, -3.0, 2.0 };
  auto facing = WithNormals(sphere, 0, vtkRBFKNNSmoothFilter::VIEWPOINT, eye);
  for (vtkIdType i = 0; i < facing->GetNumberOfPoints(); ++i)
  {
    double n[3], p[3];
    Normals(facing)->GetTuple(i, n);
    facing->GetPoint(i, p);
    const double toEye[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
    RBFKNN_CHECK(vtkMath::Dot(n, toEye) >= 0.0);
  }

  // Two noisy spheres apart: each part outward around its own centre. The oriented
  // normals survive decimation (the re-normalized mean keeps their side).
  auto two = rbfknn_test::NoisySphere(6000, 1.0, 0.01, 405);
  auto other = rbfknn_test::NoisySphere(3000, 0.5, 0.005, 406);
  for (auto& p : other)
  {
    p[0] += 4.0;
  }
  auto both = two;
  both.insert(both.end(), other.begin(), other.end());
  auto parts = WithNormals(both, 2, vtkRBFKNNSmoothFilter::CONSISTENT);
  const vtkIdType wrong = NotOutwardOfTwoSpheres(parts);
  std::printf("two noisy spheres, CONSISTENT: %lld of %lld inward\n", static_cast<long long>(wrong),
    static_cast<long long>(parts->GetNumberOfPoints()));
  RBFKNN_CHECK(wrong == 0);
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetGridResolution(20, 20, 20);
  auto decimated = rbfknn_test::Run(decimate, parts);
  RBFKNN_CHECK(decimated->GetNumberOfPoints() > 100 && Normals(decimated));
  RBFKNN_CHECK(NotOutwardOfTwoSpheres(decimated) == 0);
  std::printf("decimated to %lld points: every normal outward\n",
    static_cast<long long>(decimated->GetNumberOfPoints()));
  return EXIT_SUCCESS;
}

int TestDegenerate()
{
  // Points on a line: unit normals perpendicular to it, curvature 0.
  const double d[3] = { 1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0) };
  std::vector<Point> line;
  for (int i = 0; i < 60; ++i)
  {
    line.push_back({ 1.0 + 0.1 * i * d[0], -2.0 + 0.1 * i * d[1], 0.1 * i * d[2] });
  }
  for (int orientation : { 0, 1, 2 })
  {
    auto out = WithNormals(line, 1, orientation, { 0, 0, 10 });
    RBFKNN_CHECK(Sane(out) && out->GetNumberOfPoints() == 60);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double n[3];
      Normals(out)->GetTuple(i, n);
      RBFKNN_CHECK(std::abs(vtkMath::Dot(n, d)) < 1e-9);
      RBFKNN_CHECK(out->GetPointData()->GetArray("Curvature")->GetTuple1(i) < 1e-12);
    }
  }
  // A cube's corners with k = 8: every neighbourhood isotropic (C = 8 I, exactly, as
  // the normalization is the identity), normal (0, 0, 1), curvature 1/3.
  std::vector<Point> cube;
  for (int c = 0; c < 8; ++c)
  {
    cube.push_back({ c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0 });
  }
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfNeighbors(8);
  filter->SetRadius(10.0);
  auto iso = WithNormals(cube, 0, vtkRBFKNNSmoothFilter::NONE, { 0, 0, 0 },
    vtkRBFKNNSmoothFilter::TANGENT_PLANE, filter);
  RBFKNN_CHECK(Sane(iso));
  for (vtkIdType i = 0; i < 8; ++i)
  {
    double n[3];
    Normals(iso)->GetTuple(i, n);
    RBFKNN_CHECK(n[0] == 0.0 && n[1] == 0.0 && n[2] == 1.0);
    RBFKNN_CHECK(
      std::abs(iso->GetPointData()->GetArray("Curvature")->GetTuple1(i) - 1.0 / 3) < 1e-7);
  }
  // A point alone (kept), a pair, equal points, a single point, nothing: no NaN.
  std::vector<Point> sparse = { { 0, 0, 0 }, { 100, 0, 0 }, { 100, 0.5, 0 } };
  vtkNew<vtkRBFKNNSmoothFilter> keep;
  keep->SetMappingModeToDistance(); // written for the paper's mapping
  keep->SetRemoveOutliers(false);
  keep->SetRadius(1.0);
  auto out = WithNormals(sparse, 1, vtkRBFKNNSmoothFilter::CONSISTENT, { 0, 0, 0 },
    vtkRBFKNNSmoothFilter::TANGENT_PLANE, keep);
  RBFKNN_CHECK(Sane(out) && out->GetNumberOfPoints() == 3);
  double n[3];
  Normals(out)->GetTuple(0, n);
  RBFKNN_CHECK(n[0] == 0.0 && n[1] == 0.0 && std::abs(n[2]) == 1.0);
  Normals(out)->GetTuple(1, n);
  RBFKNN_CHECK(n[1] == 0.0); // perpendicular to the pair
  for (const auto& cloud : { std::vector<Point>(10, Point{ 2, 3, 4 }),
         std::vector<Point>(1, Point{ 2, 3, 4 }), std::vector<Point>() })
  {
    for (int orientation : { 0, 1, 2 })
    {
      auto equal = WithNormals(cloud, 2, orientation, { 0, 0, 0 });
      RBFKNN_CHECK(equal->GetNumberOfPoints() == static_cast<vtkIdType>(cloud.size()));
      RBFKNN_CHECK(Sane(equal));
      for (vtkIdType i = 0; i < equal->GetNumberOfPoints(); ++i)
      {
        Normals(equal)->GetTuple(i, n);
        RBFKNN_CHECK(n[0] == 0.0 && n[1] == 0.0 && std::abs(n[2]) == 1.0);
      }
    }
  }
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNSmoothNormals(int, char*[])
{
  RBFKNN_CHECK(TestReference() == EXIT_SUCCESS);
  RBFKNN_CHECK(TestExactShapes() == EXIT_SUCCESS);
  RBFKNN_CHECK(TestDegenerate() == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
