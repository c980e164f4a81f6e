// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOPCD.h
 * @brief A PCD file to a vtkPolyData and a vtkPointSet to a PCD file: what
 * vtkRBFKNNPCDReader and vtkRBFKNNPCDWriter run.
 *
 * Fields to arrays: x y z the points; normal_x normal_y normal_z (floating point, one
 * value each, one type) the 3-component `Normals`; rgb and rgba (4 bytes, packed
 * 0xAARRGGBB as PCL stores them, whatever their TYPE) unsigned char `RGB` (3
 * components) and `RGBA` (4); curvature `Curvature`; every other field an array of
 * its name, type and COUNT components; `_` (padding) nothing. Writing maps the same
 * arrays back. Binary data are little-endian, as on every machine PCL runs on.
 */
#ifndef rbfknnIOPCD_h
#define rbfknnIOPCD_h

#include <string>

class vtkPointSet;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{
/**
 * Read `fileName` into `output`: the points, a vertex cell each, the arrays above as
 * point data (Normals the active normals, RGB or RGBA the active scalars), and, when
 * the header has a VIEWPOINT, field data `Viewpoint` (7 doubles) and
 * `ScannerPosition` (its translation). Every size the header declares is checked
 * against the file's before anything is allocated. False, with the problem in
 * `error` and `output` empty, on a missing, truncated or malformed file; what can be
 * read despite an oddity (lines after the last point) is read, the oddity in
 * `warning`.
 */
bool ReadPCD(
  const std::string& fileName, vtkPolyData* output, std::string& error, std::string& warning);

/**
 * Write `input` to `fileName` as PCD v0.7, DATA binary or ascii: x y z (F 4 for float
 * points, else F 8), then the point-data arrays as fields (Normals or the active
 * normals as normal_x normal_y normal_z, unsigned char RGB and RGBA packed as rgb and
 * rgba, Curvature as curvature, other numeric arrays by name, spaces replaced by `_`,
 * with COUNT their components), VIEWPOINT from the field data `Viewpoint` (7 values)
 * or `ScannerPosition` (3). False, with the problem in `error`, when the file cannot
 * be written. Arrays that are not numeric or shorter than the points are left out,
 * named in `warning`.
 */
bool WritePCD(vtkPointSet* input, bool binary, const std::string& fileName, std::string& error,
  std::string& warning);
} // namespace detail
} // namespace rbfknn

#endif
