// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOPLY.h
 * @brief A PLY file's vertices to a vtkPolyData: what vtkRBFKNNPLYReader runs.
 *
 * Vertex properties to arrays: x y z the points (float if all three are float, else
 * double); nx ny nz or normal_x normal_y normal_z (float or double, one type) the
 * 3-component `Normals`; red green blue [alpha], r g b [a] or diffuse_red
 * diffuse_green diffuse_blue [diffuse_alpha] (uchar) the unsigned char `RGB` or
 * `RGBA`; consecutive NAME_0, NAME_1 ... of one type one array NAME of that many
 * components (what the writer makes of a multi-component array); every other scalar
 * property a 1-component array of its name and type. List properties and every other
 * element are skipped. rbfknnIOPLYWrite.h maps the same arrays back.
 */
#ifndef rbfknnIOPLY_h
#define rbfknnIOPLY_h

#include <string>

class vtkPolyData;

namespace rbfknn
{
namespace detail
{
/**
 * Read `fileName` into `output`: the vertex element's points, a vertex cell each, the
 * arrays above as point data (Normals the active normals, RGB or RGBA the active
 * scalars), and the header's comments and obj_info lines as the field data string
 * arrays `Comments` and `ObjInfo`. Every count the header declares is checked against
 * the file's size before anything is allocated. False, with the problem in `error`
 * and `output` empty, on a missing, truncated or malformed file.
 */
bool ReadPLY(const std::string& fileName, vtkPolyData* output, std::string& error);

} // namespace detail
} // namespace rbfknn

#endif
