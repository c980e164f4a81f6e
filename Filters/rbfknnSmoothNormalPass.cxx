// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothNormalPass.h"

#include "rbfknnSmoothNormals.h"
#include "rbfknnSmoothTangentFit.h"
#include "rbfknnSysThreads.h"

#include <algorithm>

namespace rbfknn
{
namespace detail
{

NormalPass::NormalPass(const PassSearch& search, double* normals, double* curvature,
  vtkIdType* graph, int* degree, int stride)
  : Input(&search)
  , Sorted(search.Sorted())
  , Normals(normals)
  , Curvature(curvature)
  , Graph(graph)
  , Degree(degree)
  , Stride(stride)
{
}

void NormalPass::operator()(vtkIdType begin, vtkIdType end)
{
  Scratch& scratch = this->Local.Local();
  this->Input->ForNeighborhoods(begin, end, scratch.Neighbors,
    [&](vtkIdType o, const std::vector<Neighbor>& neighbors) { this->Fit(o, neighbors); });
}

void NormalPass::Fit(vtkIdType o, const std::vector<Neighbor>& neighbors)
{
  const vtkIdType i = this->Input->Order()[o];
  const int count = static_cast<int>(neighbors.size());
  double cov[3][3];
  CenteredCovariance(
    this->Sorted, count, [&](int j) { return neighbors[j].Slot; }, this->Sorted + 3 * o, cov);
  PlaneNormal(cov, count, this->Normals + 3 * i, this->Curvature[i]);
  if (this->Graph) // by slot: Prim's walk then reads nearby memory
  {
    this->Degree[o] = std::min(count, this->Stride);
    for (int j = 0; j < this->Degree[o]; ++j)
    {
      this->Graph[o * this->Stride + j] = neighbors[j].Slot;
    }
  }
}

OpenParts OrientNormals(const PassSearch& search, const IdArray& graph, int stride,
  const IntArray& degree, DoubleArray& normals)
{
  const vtkIdType size = search.Size();
  const vtkIdType* order = search.Order();
  DoubleArray bySlot(3 * size);
  For(0, size, Grain(size, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        std::copy_n(&normals[3 * order[o]], 3, &bySlot[3 * o]);
      }
    });
  const OpenParts open = OrientConsistently(
    search.Sorted(), size, graph.data(), stride, degree.data(), order, bySlot.data());
  For(0, size, Grain(size, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        std::copy_n(&bySlot[3 * o], 3, &normals[3 * order[o]]);
      }
    });
  return open;
}

} // namespace detail
} // namespace rbfknn
