// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothNormalPass.h
 * @brief vtkRBFKNNSmoothFilter's ComputeNormals over a working set (NormalPass), and
 * the CONSISTENT orientation of what it computed (OrientNormals()).
 */
#ifndef rbfknnSmoothNormalPass_h
#define rbfknnSmoothNormalPass_h

#include "rbfknnSmoothNormals.h"
#include "rbfknnSmoothSearch.h"

#include "vtkSMPThreadLocal.h"

#include <vector>

namespace rbfknn
{
namespace detail
{

/// ComputeNormals, threaded: the plane of each point's NNSearch(p_i, k, r) in the
/// working set the search was built on (rbfknnSmoothNormals.h), by slot of the working set;
/// with a graph, also each neighbourhood's slots for the CONSISTENT orientation.
class NormalPass
{
public:
  /// `graph` and `degree`: `stride` neighbour slots and their count a sorted slot, or
  /// null for no graph.
  NormalPass(const PassSearch& search, double* normals, double* curvature, vtkIdType* graph,
    int* degree, int stride);

  void operator()(vtkIdType begin, vtkIdType end);

private:
  /// The normal and curvature of the point in slot o, and its row of the graph.
  void Fit(vtkIdType o, const std::vector<Neighbor>& neighbors);

  struct Scratch
  {
    NeighborScratch Neighbors;
  };

  const PassSearch* Input;
  const double* Sorted; // the current normalized points in SortedCloud slots
  double* Normals;      // 3 a point
  double* Curvature;    // 1 a point
  vtkIdType* Graph;     // Stride a slot (neighbour slots), or null
  int* Degree;
  int Stride;
  vtkSMPThreadLocal<Scratch> Local;
};

/// The CONSISTENT orientation of `normals` (by working-set slot, 3 a slot) over the
/// neighbour graph, in slot (spatial) order with the point ids breaking the ties; what
/// it found of open parts.
OpenParts OrientNormals(const PassSearch& search, const IdArray& graph, int stride,
  const IntArray& degree, DoubleArray& normals);

} // namespace detail
} // namespace rbfknn

#endif
