// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOPLYWrite.h
 * @brief A vtkPointSet to a PLY file: what vtkRBFKNNPLYWriter runs (the arrays of
 * rbfknnIOPLY.h, the other way).
 */
#ifndef rbfknnIOPLYWrite_h
#define rbfknnIOPLYWrite_h

#include <string>

class vtkPointSet;

namespace rbfknn
{
namespace detail
{
/**
 * Write `input` to `fileName` as PLY 1.0, binary_little_endian or ascii: one element
 * `vertex` with x y z (float for float points, else double), then the point-data
 * arrays as properties (the normals as nx ny nz, unsigned char RGB or RGBA, or
 * the active scalars when they are such, as red green blue [alpha], other arrays by
 * name, NAME_0 NAME_1 ... for several components), comments and obj_info lines from
 * the field data `Comments` and `ObjInfo`. Cells are not written. False, with the
 * problem in `error`, when the file cannot be written. Arrays that are not numeric or
 * shorter than the points are left out, and 64-bit integer arrays written as double
 * (PLY has no 64-bit integers), named in `warning`.
 */
bool WritePLY(vtkPointSet* input, bool binary, const std::string& fileName, std::string& error,
  std::string& warning);
} // namespace detail
} // namespace rbfknn

#endif
