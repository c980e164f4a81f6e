// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedNormalization.h"

#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

namespace
{
/// The sum over points of f(i) (3 values), in fixed chunks added in chunk order, so the
/// result does not depend on the thread count.
template <typename F>
void ChunkedSum(vtkIdType n, F&& f, double sum[3])
{
  constexpr vtkIdType chunk = 8192;
  const vtkIdType chunks = (n + chunk - 1) / chunk;
  std::vector<double> partial(3 * chunks, 0.0);
  rbfknn::detail::For(0, chunks, Grain(chunks, 2.0 * chunk),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        double* s = &partial[3 * c];
        for (vtkIdType i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i)
        {
          f(i, s);
        }
      }
    });
  sum[0] = sum[1] = sum[2] = 0.0;
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += partial[3 * c + a];
    }
  }
}
} // namespace

Normalization ComputeNormalization(
  const Coordinates& xyz, const std::function<void(double*, int)>& reduce)
{
  Normalization frame;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  double sum[4];
  ChunkedSum(
    n,
    [&](vtkIdType i, double* s)
    {
      s[0] += xyz[3 * i];
      s[1] += xyz[3 * i + 1];
      s[2] += xyz[3 * i + 2];
    },
    sum);
  sum[3] = static_cast<double>(n);
  if (reduce)
  {
    reduce(sum, 4);
  }
  if (sum[3] == 0.0)
  {
    return frame;
  }
  for (int c = 0; c < 3; ++c)
  {
    frame.Center[c] = sum[c] / sum[3];
  }
  // Second pass on the centred values: no cancellation far from the origin.
  double var[3];
  ChunkedSum(
    n,
    [&](vtkIdType i, double* s)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = xyz[3 * i + c] - frame.Center[c];
        s[c] += d * d;
      }
    },
    var);
  if (reduce)
  {
    reduce(var, 3);
  }
  frame.Scale = std::sqrt((var[0] + var[1] + var[2]) / (3.0 * sum[3]));
  return frame;
}

namespace
{
/// xyz[3 i + c] <- f(c, xyz[3 i + c]), threaded.
template <typename F>
void TransformCoordinates(Coordinates& xyz, F&& f)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  double* q = xyz.data();
  rbfknn::detail::For(0, n, Grain(n, 2),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          q[3 * i + c] = f(c, q[3 * i + c]);
        }
      }
    });
}
} // namespace

void ToNormalized(const Normalization& frame, Coordinates& xyz)
{
  const double inv = 1.0 / frame.Scale;
  TransformCoordinates(xyz, [&](int c, double v) { return (v - frame.Center[c]) * inv; });
}

void FromNormalized(const Normalization& frame, Coordinates& xyz)
{
  TransformCoordinates(xyz, [&](int c, double v) { return frame.Center[c] + frame.Scale * v; });
}

} // namespace detail
} // namespace rbfknn
