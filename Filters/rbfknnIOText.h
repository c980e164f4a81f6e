// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOText.h
 * @brief A text cloud (XYZ, CSV, PTS) to a vtkPolyData and a vtkPointSet to one: what
 * vtkRBFKNNTextReader and vtkRBFKNNTextWriter run. rbfknnIOTextLayout.h decides the
 * lines' roles and the columns' arrays.
 */
#ifndef rbfknnIOText_h
#define rbfknnIOText_h

#include <string>

class vtkPointSet;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{
/**
 * Read `fileName` into `output`: one vertex a row, the arrays of
 * TextLayoutFromHeader() or TextLayoutWithoutHeader() as point data (Normals the
 * active normals, RGB or RGBA the active scalars). The points and each floating-point
 * array are float when float keeps every value the text gives (the shortest float
 * text of each reads back as the same number), else double; colours that are
 * integers in 0..255 are unsigned char, in 0..65535 unsigned short. Blank lines,
 * comment lines (`#`, `//`) and PTS count lines (one integer) are skipped; the counts
 * are compared with the rows (a mismatch is a `warning`, the rows win). False, with
 * the file's line number and problem in `error` and `output` empty, on a missing,
 * empty or binary file, a line that is not numbers, rows of different lengths, fewer
 * than 3 columns or no rows. Memory: the file and 8 bytes a value.
 */
bool ReadText(
  const std::string& fileName, vtkPolyData* output, std::string& error, std::string& warning);

/**
 * Write `input` to `fileName` as a header line and one line a point, values separated
 * by `separator` (',' or ' '): x y z, Normals (or the active normals) as nx ny nz,
 * unsigned char RGB and RGBA as r g b [a], every other numeric point-data array as a
 * column of its name (blanks and separators replaced by `_`, a suffix where a name is
 * taken) or, with several components, name_0 name_1 ...; floating-point values in the
 * shortest form that reads back to the same bits. False, with `error`, when the file
 * cannot be written; arrays that are not numeric or shorter than the points are left
 * out, named in `warning`.
 */
bool WriteText(vtkPointSet* input, char separator, const std::string& fileName, std::string& error,
  std::string& warning);
} // namespace detail
} // namespace rbfknn

#endif
