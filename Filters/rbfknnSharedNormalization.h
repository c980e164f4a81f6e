// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedNormalization.h
 * @brief The normalization frame of a cloud (Documentation/Algorithm.md step 1): mean and isotropic
 * scale.
 */
#ifndef rbfknnSharedNormalization_h
#define rbfknnSharedNormalization_h

#include "rbfknnSysBuffer.h"

#include <functional>

namespace rbfknn
{
namespace detail
{

/**
 * Documentation/Algorithm.md step 1: mean and isotropic scale s = sqrt((sd_x^2 + sd_y^2 +
 * sd_z^2)/3) (population standard deviations), both accumulated in double in a fixed order.
 */
struct Normalization
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Scale = 0.0;
};
/// With `reduce`, the sums (coordinates, count, squared deviations) are reduced
/// over all pieces of a distributed cloud before use (rbfknnSharedDistributed.h).
Normalization ComputeNormalization(
  const Coordinates& xyz, const std::function<void(double*, int)>& reduce = nullptr);

/// xyz <- (xyz - Center) / Scale (Scale > 0).
void ToNormalized(const Normalization& frame, Coordinates& xyz);

/// xyz <- Center + Scale xyz, back to data units.
void FromNormalized(const Normalization& frame, Coordinates& xyz);

} // namespace detail
} // namespace rbfknn

#endif
