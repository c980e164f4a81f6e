// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// FeaturePreserving (TANGENT_PLANE): the filter against a literal version (brute-force
// NNSearch, the normals from vtkMath::Jacobi, the bilateral rounds and the moves onto
// the neighbours' planes over plain arrays) to 1e-12 relative; then its properties:
// exact planes stay put, translation, rotation and scaling commute with it, a noisy
// cube's 90-degree edges come out sharper than without it (at most 0.6x as far from the
// surface after 4 passes), 1 and 2 threads the same bits, and the switch off (or in the
// DISTANCE mode) changes nothing.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkSMPTools.h"
#include "vtkTransform.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

namespace
{
using rbfknn_test::Point;

double Dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The plain mode's frame of `pts`: the eigenvectors of their covariance about their
/// mean (vtkMath::Jacobi), by decreasing eigenvalue, into axes[0] = t1, axes[1] = t2,
/// axes[2] = n; false where the plane is undefined.
bool JacobiFrame(const std::vector<Point>& pts, Point axes[3])
{
  Point c{ 0, 0, 0 };
  for (const Point& p : pts)
  {
    for (int a = 0; a < 3; ++a)
    {
      c[a] += p[a] / pts.size();
    }
  }
  // The six distinct entries of the symmetric covariance.
  static const int entries[6][2] = { { 0, 0 }, { 0, 1 }, { 0, 2 }, { 1, 1 }, { 1, 2 }, { 2, 2 } };
  double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (const Point& p : pts)
  {
    for (const auto& e : entries)
    {
      cov[e[0]][e[1]] += (p[e[0]] - c[e[0]]) * (p[e[1]] - c[e[1]]);
    }
  }
  for (const auto& e : entries)
  {
    cov[e[1]][e[0]] = cov[e[0]][e[1]];
  }
  double lambda[3], v[3][3];
  double* rows[3] = { cov[0], cov[1], cov[2] };
  double* vectors[3] = { v[0], v[1], v[2] };
  vtkMath::Jacobi(rows, lambda, vectors);
  if (!(lambda[0] > 0) || lambda[1] <= 1e-12 * lambda[0] || lambda[0] == lambda[2])
  {
    return false;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    axes[axis] = { v[0][axis], v[1][axis], v[2][axis] };
  }
  return true;
}

/// The normal of the plain mode's plane of the points q[nb[j]]; false where undefined.
bool JacobiNormal(const std::vector<Point>& q, const std::vector<int>& nb, Point& normal)
{
  std::vector<Point> members;
  for (int id : nb)
  {
    members.push_back(q[id]);
  }
  Point axes[3];
  if (!JacobiFrame(members, axes))
  {
    return false;
  }
  normal = axes[2];
  return true;
}

/// The plain TANGENT_PLANE move of q[i] with neighbourhood nb (nearest first): the
/// plane of nb from vtkMath::Jacobi, the m x m matrix of mean heights (empty cells: the
/// mean height), and the least-squares fit of A + Q (a^2 + b^2) over the g x g window
/// from its normal equations; q[i] + A n. False where the plane is undefined.
bool PlainMove(const std::vector<Point>& q, size_t i, const std::vector<int>& nb, int m,
  vtkRBFKNNSmoothFilter* opt, Point& y)
{
  const size_t kp = nb.size();
  std::vector<Point> d(kp);
  for (size_t j = 0; j < kp; ++j)
  {
    d[j] = { q[nb[j]][0] - q[i][0], q[nb[j]][1] - q[i][1], q[nb[j]][2] - q[i][2] };
  }
  Point axes[3];
  if (!JacobiFrame(d, axes))
  {
    return false;
  }
  const Point &t1 = axes[0], &t2 = axes[1], &normal = axes[2];
  const int half = m / 2;
  const double cell = 2.0 * std::sqrt(Dot(d.back(), d.back())) / m;
  std::vector<std::vector<double>> sum(m, std::vector<double>(m, 0.0)), count = sum;
  double meanHeight = 0;
  for (size_t j = 0; j < kp; ++j)
  {
    const double h = Dot(d[j], normal);
    const int row = std::max(-half, std::min(half, int(std::floor(Dot(d[j], t2) / cell + 0.5))));
    const int col = std::max(-half, std::min(half, int(std::floor(Dot(d[j], t1) / cell + 0.5))));
    sum[half + row][half + col] += h;
    count[half + row][half + col] += 1;
    meanHeight += h / kp;
  }
  const int g = opt->GetKernelSize(), hg = g / 2;
  double s0 = 0, s1 = 0, s2 = 0, b0 = 0, b1 = 0;
  for (int a = -hg; a <= hg; ++a)
  {
    for (int b = -hg; b <= hg; ++b)
    {
      const double R = a * a + b * b;
      const double G = std::exp(-R / (2 * opt->GetSigmaScale() * opt->GetSigmaScale()));
      const double W = count[half + a][half + b];
      const double H = W > 0 ? sum[half + a][half + b] / W : meanHeight;
      s0 += G;
      s1 += G * R;
      s2 += G * R * R;
      b0 += G * H;
      b1 += G * R * H;
    }
  }
  const double det = s0 * s2 - s1 * s1;
  const double A = det > 1e-12 * s0 * s2 ? (s2 * b0 - s1 * b1) / det : b0 / s0;
  y = { q[i][0] + A * normal[0], q[i][1] + A * normal[1], q[i][2] + A * normal[2] };
  return true;
}

/// One FeaturePreserving pass over q with neighbourhoods nb (nearest first): the
/// normals, three rounds of bilateral filtering (Gaussian in 1 - |cos| of width
/// 1 - cos FeatureAngle); then each point with a member whose normal is more than
/// FeatureAngle from its own moves along its normal by the mean of its offsets to the
/// planes of the other members, each times n_j . n_i; the others move as in the plain
/// mode (the points with fewer than 3 members stay).
std::vector<Point> FeaturePass(const std::vector<Point>& q, const std::vector<std::vector<int>>& nb,
  int m, vtkRBFKNNSmoothFilter* opt)
{
  const size_t n = q.size();
  std::vector<Point> normal(n, Point{ 0, 0, 0 });
  std::vector<bool> valid(n, false);
  for (size_t i = 0; i < n; ++i)
  {
    valid[i] = nb[i].size() >= 3 && JacobiNormal(q, nb[i], normal[i]);
  }
  const double width = 1.0 - std::cos(opt->GetFeatureAngle() * vtkMath::Pi() / 180.0);
  for (int round = 0; round < 3; ++round)
  {
    std::vector<Point> next = normal;
    for (size_t i = 0; i < n; ++i)
    {
      if (!valid[i])
      {
        continue;
      }
      Point sum{ 0, 0, 0 };
      for (int j : nb[i])
      {
        if (!valid[j])
        {
          continue;
        }
        const double c = Dot(normal[i], normal[j]);
        const double w = std::exp(-std::pow((1.0 - std::abs(c)) / width, 2)) * (c < 0 ? -1 : 1);
        for (int a = 0; a < 3; ++a)
        {
          sum[a] += w * normal[j][a];
        }
      }
      const double norm = std::sqrt(Dot(sum, sum));
      if (norm > 0)
      {
        next[i] = { sum[0] / norm, sum[1] / norm, sum[2] / norm };
      }
    }
    normal = next;
  }
  const double cone = std::cos(opt->GetFeatureAngle() * vtkMath::Pi() / 180.0);
  std::vector<Point> out = q;
  for (size_t i = 0; i < n; ++i)
  {
    if (!valid[i])
    {
      continue;
    }
    double offset = 0;
    int face = 0, other = 0;
    for (int j : nb[i])
    {
      if (!valid[j])
      {
        continue;
      }
      if (std::abs(Dot(normal[i], normal[j])) < cone)
      {
        ++other;
        continue;
      }
      const Point d{ q[j][0] - q[i][0], q[j][1] - q[i][1], q[j][2] - q[i][2] };
      offset += Dot(d, normal[j]) * Dot(normal[j], normal[i]);
      ++face;
    }
    if (other == 0)
    {
      PlainMove(q, i, nb[i], m, opt, out[i]);
      continue;
    }
    for (int a = 0; a < 3 && face > 0; ++a)
    {
      out[i][a] += offset / face * normal[i][a];
    }
  }
  return out;
}

/// The literal filter: normalization, brute-force NNSearch within the fixed radius,
/// the neighbour-count outliers (fewer than 3) removed after each pass.
std::vector<Point> Literal(const std::vector<Point>& input, vtkRBFKNNSmoothFilter* opt)
{
  const double n = static_cast<double>(input.size());
  Point mu{ 0, 0, 0 };
  for (const auto& p : input)
  {
    for (int c = 0; c < 3; ++c)
    {
      mu[c] += p[c] / n;
    }
  }
  double var = 0;
  for (const auto& p : input)
  {
    var += rbfknn_test::Dist2(p, mu) / (3 * n);
  }
  const double s = std::sqrt(var), r = opt->GetRadius() / s;
  std::vector<Point> q;
  for (const auto& p : input)
  {
    q.push_back({ (p[0] - mu[0]) / s, (p[1] - mu[1]) / s, (p[2] - mu[2]) / s });
  }
  const int m = vtkRBFKNNSmoothFilter::GetMappingMatrixSide(opt->GetNumberOfNeighbors());
  for (int it = 0; it < opt->GetNumberOfIterations(); ++it)
  {
    std::vector<std::vector<int>> nb(q.size());
    for (size_t i = 0; i < q.size(); ++i)
    {
      std::vector<int> order(q.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(),
        [&](int a, int b)
        {
          const double da = rbfknn_test::Dist2(q[a], q[i]), db = rbfknn_test::Dist2(q[b], q[i]);
          return da < db || (da == db && a < b);
        });
      for (int id : order)
      {
        if (static_cast<int>(nb[i].size()) == opt->GetNumberOfNeighbors() ||
          rbfknn_test::Dist2(q[id], q[i]) > r * r)
        {
          break;
        }
        nb[i].push_back(id);
      }
    }
    const std::vector<Point> moved = FeaturePass(q, nb, m, opt);
    std::vector<Point> next;
    for (size_t i = 0; i < q.size(); ++i)
    {
      if (nb[i].size() >= 3) // fewer: an outlier, removed
      {
        next.push_back(moved[i]);
      }
    }
    q.swap(next);
  }
  for (auto& p : q)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = mu[c] + s * p[c];
    }
  }
  return q;
}

vtkSmartPointer<vtkRBFKNNSmoothFilter> Features(int iterations, bool on = true)
{
  auto filter = vtkSmartPointer<vtkRBFKNNSmoothFilter>::New();
  filter->SetMappingModeToTangentPlane();
  filter->SetFeaturePreserving(on);
  filter->SetNumberOfIterations(iterations);
  return filter;
}

/// n points on the surface of the unit cube, with Gaussian noise of sd sigma.
std::vector<Point> NoisyCube(int n, double sigma, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Point> pts(n);
  for (int i = 0; i < n; ++i)
  {
    const int face = i % 6;
    pts[i] = { unit(rng), unit(rng), unit(rng) };
    pts[i][face / 2] = face % 2;
    for (double& c : pts[i])
    {
      c += noise(rng);
    }
  }
  return pts;
}

/// The distances from p to the unit cube's surface and to its nearest edge.
void CubeDistances(const Point& p, double& surface, double& edge)
{
  double outside = 0, inside = 1e300;
  for (double c : p)
  {
    const double excess = std::max({ -c, c - 1.0, 0.0 });
    outside += excess * excess;
    inside = std::min({ inside, c, 1.0 - c });
  }
  surface = outside > 0 ? std::sqrt(outside) : inside;
  edge = 1e300;
  for (int a = 0; a < 3; ++a) // the edges along axis a
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double along = std::max({ -p[a], p[a] - 1.0, 0.0 });
    for (double eb : { 0.0, 1.0 })
    {
      for (double ec : { 0.0, 1.0 })
      {
        edge = std::min(
          edge, std::sqrt((p[b] - eb) * (p[b] - eb) + (p[c] - ec) * (p[c] - ec) + along * along));
      }
    }
  }
}

/// The RMS distance to the cube's surface of the points within `band` of an edge.
double CreaseRMS(const std::vector<Point>& pts, double band)
{
  double sum = 0;
  int count = 0;
  for (const auto& p : pts)
  {
    double surface, edge;
    CubeDistances(p, surface, edge);
    if (edge <= band)
    {
      sum += surface * surface;
      ++count;
    }
  }
  return std::sqrt(sum / std::max(count, 1));
}

std::vector<double> Bits(vtkPolyData* out)
{
  auto* data = vtkDoubleArray::SafeDownCast(out->GetPoints()->GetData());
  return std::vector<double>(
    data->GetPointer(0), data->GetPointer(0) + 3 * out->GetNumberOfPoints());
}

/// The filter, configured, against the literal version with its parameters.
int CompareWithLiteral(
  const char* name, const std::vector<Point>& pts, vtkRBFKNNSmoothFilter* filter)
{
  const auto expected = Literal(pts, filter);
  const auto got = rbfknn_test::GetPoints(rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts)));
  double scale = 1.0;
  for (const auto& p : expected)
  {
    scale = std::max({ scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
  }
  const double diff =
    got.size() == expected.size() ? rbfknn_test::MaxDifference(got, expected) : 1e300;
  std::printf("literal, %-22s k=%2d g=%d it=%d: %zu -> %zu points (literal %zu), max diff %.3g\n",
    name, filter->GetNumberOfNeighbors(), filter->GetKernelSize(), filter->GetNumberOfIterations(),
    pts.size(), got.size(), expected.size(), diff);
  return diff <= 1e-12 * scale ? 0 : 1;
}
} // namespace

int TestRBFKNNSmoothFeatures(int, char*[])
{
  // The literal version: a noisy cube (edges, corners), a noisy sphere, a sparse box
  // (k' < k, outliers).
  {
    const auto cube = NoisyCube(600, 0.01, 51);
    const auto sphere = rbfknn_test::NoisySphere(400, 1.0, 0.03, 52);
    const auto sparse = rbfknn_test::UniformBox(60, 0.0, 2.0, 53);
    int failures = 0, cases = 0;
    for (int k : { 9, 25 })
    {
      for (int g : { 3, 5 })
      {
        for (int it = 1; it <= 3 && g <= vtkRBFKNNSmoothFilter::GetMappingMatrixSide(k); it += 2)
        {
          auto filter = Features(it);
          filter->SetNumberOfNeighbors(k);
          filter->SetKernelSize(g);
          filter->SetRadius(0.3);
          failures += CompareWithLiteral("cube", cube, filter);
          filter->SetRadius(0.5);
          failures += CompareWithLiteral("sphere", sphere, filter);
          failures += CompareWithLiteral("sparse box", sparse, filter);
          cases += 3;
        }
      }
    }
    auto wide = Features(2);
    wide->SetSigmaScale(2.5);
    wide->SetRadius(0.5);
    failures += CompareWithLiteral("cube, SigmaScale 2.5", cube, wide);
    ++cases;
    for (double angle : { 10.0, 35.0 })
    {
      auto crease = Features(2);
      crease->SetRadius(0.3);
      crease->SetFeatureAngle(angle);
      failures += CompareWithLiteral(
        angle < 20 ? "cube, FeatureAngle 10" : "cube, FeatureAngle 35", cube, crease);
      ++cases;
    }
    {
      auto clamped = Features(1);
      clamped->SetFeatureAngle(120.0);
      RBFKNN_CHECK(clamped->GetFeatureAngle() == 89.0);
    }
    std::printf("%d of %d cases agree with the literal version\n", cases - failures, cases);
    RBFKNN_CHECK(failures == 0);
  }
  // An exact, tilted plane: every height is 0 up to rounding, so nothing moves.
  {
    std::mt19937_64 rng(54);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Point> plane(3000);
    for (auto& p : plane)
    {
      const double a = unit(rng), b = unit(rng);
      p = { 3 + 0.8 * a - 0.36 * b, -2 + 0.6 * a + 0.48 * b, 5 + 0.8 * b };
    }
    const auto out =
      rbfknn_test::GetPoints(rbfknn_test::Run(Features(3), rbfknn_test::MakeCloud(plane)));
    const double moved = rbfknn_test::MaxDifference(out, plane);
    std::printf("tilted plane, 3 iterations: points moved at most %.3g\n", moved);
    RBFKNN_CHECK(out.size() == plane.size() && moved <= 1e-14);
  }
  // Translation, rotation and uniform scaling commute with the filter.
  const auto cube = NoisyCube(6000, 0.008, 55);
  {
    const auto base =
      rbfknn_test::GetPoints(rbfknn_test::Run(Features(2), rbfknn_test::MakeCloud(cube)));
    vtkNew<vtkTransform> translation, rotation, growth, shrinking;
    translation->Translate(1000, -2000, 500);
    rotation->RotateWXYZ(37, 1, 2, 3);
    growth->Scale(37.5, 37.5, 37.5);
    shrinking->Scale(1e-4, 1e-4, 1e-4);
    for (vtkTransform* transform :
      { translation.Get(), rotation.Get(), growth.Get(), shrinking.Get() })
    {
      auto apply = [&](const std::vector<Point>& pts)
      {
        std::vector<Point> out(pts.size());
        for (size_t i = 0; i < pts.size(); ++i)
        {
          transform->TransformPoint(pts[i].data(), out[i].data());
        }
        return out;
      };
      const auto expected = apply(base);
      const auto got =
        rbfknn_test::GetPoints(rbfknn_test::Run(Features(2), rbfknn_test::MakeCloud(apply(cube))));
      double magnitude = 0;
      for (const auto& p : expected)
      {
        magnitude = std::max({ magnitude, std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
      }
      const double diff =
        got.size() == expected.size() ? rbfknn_test::MaxDifference(got, expected) : 1e300;
      std::printf("transformed: %zu points, max difference %.3g (coordinates up to %.3g)\n",
        got.size(), diff, magnitude);
      RBFKNN_CHECK(diff <= 1e-10 * magnitude);
    }
  }
  // A noisy cube (0.5% of the diagonal): its 90-degree edges come out sharper with the
  // option than without, after 4 passes at most 0.6x as far from the surface.
  {
    const auto noisy = NoisyCube(30000, 0.005 * std::sqrt(3.0), 56);
    const double band = 0.01 * std::sqrt(3.0);
    const double input = CreaseRMS(noisy, band);
    for (int it : { 1, 4 })
    {
      const auto plain = rbfknn_test::GetPoints(
        rbfknn_test::Run(Features(it, false), rbfknn_test::MakeCloud(noisy)));
      const auto sharp =
        rbfknn_test::GetPoints(rbfknn_test::Run(Features(it), rbfknn_test::MakeCloud(noisy)));
      const double p = CreaseRMS(plain, band), f = CreaseRMS(sharp, band);
      std::printf("noisy cube, %d iteration(s): RMS near the edges %.5f (input %.5f), %.5f with "
                  "FeaturePreserving (x%.3f)\n",
        it, p, input, f, f / p);
      RBFKNN_CHECK(f < (it == 1 ? 1.0 : 0.6) * p);
    }
  }
  // 1 and 2 threads: the same bits; off, or in the DISTANCE mode: nothing changes.
  {
    auto cloud = rbfknn_test::MakeCloud(cube);
    RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
    std::vector<double> reference;
    for (int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      const auto bits = Bits(rbfknn_test::Run(Features(2), cloud));
      if (reference.empty())
      {
        reference = bits;
      }
      std::printf("%d thread(s): %zu values\n", threads, bits.size());
      RBFKNN_CHECK(bits.size() == reference.size() &&
        std::memcmp(bits.data(), reference.data(), bits.size() * sizeof(double)) == 0);
    }
    auto toggled = Features(2);
    toggled->FeaturePreservingOn();
    toggled->FeaturePreservingOff();
    const auto plain = Bits(rbfknn_test::Run(Features(2, false), cloud));
    const auto off = Bits(rbfknn_test::Run(toggled, cloud));
    RBFKNN_CHECK(plain == off && plain != reference);
    vtkNew<vtkRBFKNNSmoothFilter> distance, distanceFeatures;
    distance->SetMappingModeToDistance();
    distanceFeatures->SetMappingModeToDistance();
    distanceFeatures->FeaturePreservingOn();
    RBFKNN_CHECK(
      Bits(rbfknn_test::Run(distance, cloud)) == Bits(rbfknn_test::Run(distanceFeatures, cloud)));
    RBFKNN_CHECK(!vtkNew<vtkRBFKNNSmoothFilter>()->GetFeaturePreserving());
    std::printf("off, and in the Distance mode: unchanged\n");
  }
  return EXIT_SUCCESS;
}
