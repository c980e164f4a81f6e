// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothNormals.h"

#include "rbfknnSmoothTangentFit.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <vector>

namespace rbfknn
{
namespace detail
{

bool PlaneNormal(const double cov[3][3], int count, double n[3], double& curvature)
{
  double lambda[3], t1[3], t2[3];
  if (count >= 3 && TangentBasis(cov, lambda, t1, t2, n))
  {
    const double sum = lambda[0] + lambda[1] + lambda[2];
    curvature = std::max(0.0, lambda[2]) / sum;
    return true;
  }
  curvature = 0.0;
  n[0] = 0.0;
  n[1] = 0.0;
  n[2] = 1.0;
  const double trace = cov[0][0] + cov[1][1] + cov[2][2];
  if (!(trace > 0.0))
  {
    return false; // one member, or all at one place
  }
  const double q = trace / 3.0;
  const double spread = (cov[0][0] - q) * (cov[0][0] - q) + (cov[1][1] - q) * (cov[1][1] - q) +
    (cov[2][2] - q) * (cov[2][2] - q) +
    2.0 * (cov[0][1] * cov[0][1] + cov[0][2] * cov[0][2] + cov[1][2] * cov[1][2]);
  if (!(spread > 0.0))
  {
    curvature = 1.0 / 3.0; // isotropic: lambda_1 = lambda_2 = lambda_3
    return false;
  }
  // A line (or nearly one): its direction is C's longest row, C ~ lambda_1 d d^T.
  double best;
  const int row = Longest(cov, best);
  double d[3];
  const double inverse = 1.0 / std::sqrt(best);
  for (int a = 0; a < 3; ++a)
  {
    d[a] = cov[row][a] * inverse;
  }
  int least = std::abs(d[0]) <= std::abs(d[1]) ? 0 : 1;
  least = std::abs(d[2]) < std::abs(d[least]) ? 2 : least;
  double axis[3] = { 0.0, 0.0, 0.0 };
  axis[least] = 1.0;
  double perpendicular[3];
  vtkMath::Cross(d, axis, perpendicular);
  if (vtkMath::Normalize(perpendicular) > 0.0)
  {
    std::copy_n(perpendicular, 3, n);
  }
  return false;
}

namespace
{
/// The symmetric neighbour graph in compressed rows, self-loops and repeats dropped.
struct Adjacency
{
  std::vector<vtkIdType> Start, Targets;

  Adjacency(vtkIdType n, const vtkIdType* graph, int stride, const int* degree)
    : Start(n + 1, 0)
  {
    auto forEachEdge = [&](auto&& visit)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int j = 0; j < degree[i]; ++j)
        {
          const vtkIdType t = graph[i * stride + j];
          if (t != i)
          {
            visit(i, t);
          }
        }
      }
    };
    forEachEdge(
      [&](vtkIdType a, vtkIdType b)
      {
        ++this->Start[a + 1];
        ++this->Start[b + 1];
      });
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->Start[i + 1] += this->Start[i];
    }
    this->Targets.resize(this->Start[n]);
    std::vector<vtkIdType> fill(this->Start.begin(), this->Start.end() - 1);
    forEachEdge(
      [&](vtkIdType a, vtkIdType b)
      {
        this->Targets[fill[a]++] = b;
        this->Targets[fill[b]++] = a;
      });
  }
};

/// The sign of one part of the graph: the flux of the position about the part's
/// centroid c through its normals, sum (p - c) . n, which on a closed surface is three
/// times the enclosed volume over the area a point stands for, so positive when the
/// normals point out, whatever the shape (the divergence theorem); every point votes,
/// none decides alone. Summed in point id order. Sorts `members` by id and returns
/// |sum n| / |members|, 0 on a closed surface sampled evenly, 1 on a plane.
double OrientOutward(
  const double* xyz, const vtkIdType* ids, std::vector<vtkIdType>& members, double* normals)
{
  auto id = [ids](vtkIdType v) { return ids ? ids[v] : v; };
  std::sort(
    members.begin(), members.end(), [&](vtkIdType a, vtkIdType b) { return id(a) < id(b); });
  double centroid[3] = { 0.0, 0.0, 0.0 };
  for (const vtkIdType v : members)
  {
    for (int a = 0; a < 3; ++a)
    {
      centroid[a] += xyz[3 * v + a];
    }
  }
  for (double& c : centroid)
  {
    c /= static_cast<double>(members.size());
  }
  double flux = 0.0;
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (const vtkIdType v : members)
  {
    for (int a = 0; a < 3; ++a)
    {
      flux += (xyz[3 * v + a] - centroid[a]) * normals[3 * v + a];
      sum[a] += normals[3 * v + a];
    }
  }
  if (flux < 0.0)
  {
    for (const vtkIdType v : members)
    {
      for (int a = 0; a < 3; ++a)
      {
        normals[3 * v + a] = -normals[3 * v + a];
      }
    }
  }
  return vtkMath::Norm(sum) / static_cast<double>(members.size());
}
} // namespace

OpenParts OrientConsistently(const double* xyz, vtkIdType n, const vtkIdType* graph, int stride,
  const int* degree, const vtkIdType* ids, double* normals)
{
  OpenParts open;
  const double sizeable = std::max(2.0, OpenPartMinimumShare * static_cast<double>(n));
  const Adjacency adjacency(n, graph, stride, degree);
  auto id = [ids](vtkIdType v) { return ids ? ids[v] : v; };
  auto flip = [&](vtkIdType v)
  {
    for (int a = 0; a < 3; ++a)
    {
      normals[3 * v + a] = -normals[3 * v + a];
    }
  };
  // The vertices by increasing point id: the roots are taken in this order.
  std::vector<vtkIdType> byId(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    byId[v] = v;
  }
  if (ids)
  {
    std::sort(
      byId.begin(), byId.end(), [ids](vtkIdType a, vtkIdType b) { return ids[a] < ids[b]; });
  }
  // Prim's algorithm with a lazy heap of (weight, point id, parent id), smallest first;
  // an entry is pushed only when it improves the vertex's best (weight, parent id),
  // which leaves the tree as the full heap would give it.
  struct Entry
  {
    double Weight;
    vtkIdType Id, ParentId, Vertex, Parent;
    bool operator>(const Entry& other) const
    {
      return std::tie(this->Weight, this->Id, this->ParentId) >
        std::tie(other.Weight, other.Id, other.ParentId);
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<double> bestWeight(n, HUGE_VAL);
  std::vector<vtkIdType> bestParent(n, -1); // the id of the best parent so far
  std::vector<unsigned char> visited(n, 0);
  std::vector<vtkIdType> members; // the vertices of the current part
  for (const vtkIdType root : byId)
  {
    if (visited[root])
    {
      continue;
    }
    members.clear();
    heap.push(Entry{ 0.0, id(root), id(root), root, root });
    while (!heap.empty())
    {
      const Entry top = heap.top();
      heap.pop();
      const vtkIdType v = top.Vertex;
      if (visited[v])
      {
        continue;
      }
      visited[v] = 1;
      members.push_back(v);
      if (top.Parent != v && vtkMath::Dot(normals + 3 * top.Parent, normals + 3 * v) < 0.0)
      {
        flip(v);
      }
      const vtkIdType vId = id(v);
      for (vtkIdType e = adjacency.Start[v]; e < adjacency.Start[v + 1]; ++e)
      {
        const vtkIdType t = adjacency.Targets[e];
        if (visited[t])
        {
          continue;
        }
        const double w = 1.0 - std::abs(vtkMath::Dot(normals + 3 * v, normals + 3 * t));
        if (w < bestWeight[t] || (w == bestWeight[t] && vId < bestParent[t]))
        {
          bestWeight[t] = w;
          bestParent[t] = vId;
          heap.push(Entry{ w, id(t), vId, t, v });
        }
      }
    }
    const double meanNormal = OrientOutward(xyz, ids, members, normals);
    if (static_cast<double>(members.size()) >= sizeable && meanNormal > OpenPartMeanNormal)
    {
      open.Points += static_cast<vtkIdType>(members.size());
      open.MeanNormal = std::max(open.MeanNormal, meanNormal);
    }
  }
  return open;
}

} // namespace detail
} // namespace rbfknn
