// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnFrame.h
 * @brief The normalization frame of a cloud (Documentation/Algorithm.md step 1): mean and isotropic
 * scale.
 */
#ifndef rbfknnFrame_h
#define rbfknnFrame_h

#include "rbfknnBuffer.h"

#include <functional>

namespace rbfknn
{
namespace detail
{

/**
 * Documentation/Algorithm.md step 1: mean and isotropic scale s = sqrt((sd_x^2 + sd_y^2 +
 * sd_z^2)/3) (population standard deviations), both accumulated in double in a fixed order.
 */
struct Frame
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Scale = 0.0;
};
/// With `reduce`, the sums (coordinates, count, squared deviations) are reduced
/// over all pieces of a distributed cloud before use (rbfknnDistributed.h).
Frame ComputeFrame(
  const Coordinates& xyz, const std::function<void(double*, int)>& reduce = nullptr);

/// xyz <- (xyz - Center) / Scale (Scale > 0).
void ToFrame(const Frame& frame, Coordinates& xyz);

/// xyz <- Center + Scale xyz, back to data units.
void FromFrame(const Frame& frame, Coordinates& xyz);

} // namespace detail
} // namespace rbfknn

#endif
