// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What nanoflann's kd-tree reads of a cloud of n points, 3 doubles each (the buffer
 * must outlive the tree), for the benchmarks that time or measure with it.
 */
#ifndef RBFKNNNanoflannCloud_h
#define RBFKNNNanoflannCloud_h

#include <cstddef>

struct NanoflannCloud
{
  const double* P;
  std::size_t N;
  std::size_t kdtree_get_point_count() const { return this->N; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return this->P[3 * i + d]; }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false; // nanoflann computes the bounding box itself
  }
};

#endif
