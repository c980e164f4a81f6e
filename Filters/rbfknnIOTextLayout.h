// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOTextLayout.h
 * @brief The shape of a text cloud (XYZ, CSV, PTS): how a line splits into values,
 * which lines are headers, comments and PTS count lines, and which columns make which
 * array, from the header's names or, without a header, from the number of columns and
 * their values.
 */
#ifndef rbfknnIOTextLayout_h
#define rbfknnIOTextLayout_h

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rbfknn
{
namespace detail
{
/// How the values of a line are separated.
enum class TextSeparator
{
  Blanks,    ///< runs of spaces and tabs
  Comma,     ///< `,` (blanks around a value are ignored)
  Semicolon, ///< `;` (a value may use a decimal comma)
};

/// `;` if the line has one, else `,` if it has one, else blanks.
TextSeparator DetectTextSeparator(std::string_view line);

/**
 * The fields of `line` (blanks around each trimmed); in Comma and Semicolon mode one
 * empty field after a trailing separator is dropped.
 */
void SplitTextLine(
  std::string_view line, TextSeparator separator, std::vector<std::string_view>& fields);

/// `text` as a number (a leading `+`, and with `decimalComma` a `,` for `.`, accepted).
bool ParseTextNumber(std::string_view text, bool decimalComma, double& value);

/// A line with one field, a non-negative integer: a PTS point count.
bool IsTextCountLine(std::string_view line, std::size_t& count);

/**
 * The names of a header line (a leading `//` or `#` removed, quotes stripped), or
 * false when `line` is not one: a header has at least one field that is not a number,
 * and a commented line (`#`, `//`) is a header only if it names x, y and z.
 */
bool ParseTextHeader(std::string_view line, std::vector<std::string>& names);

/// The name a header column is matched by: lower case, CloudCompare's `scalar_` off.
std::string TextMatchName(const std::string& name);

/// `name` is `prefix_<k>`, k an integer of one or two digits: a component's column.
bool TextComponentName(const std::string& name, std::string& prefix, int& k);

/// What one output array is made of.
struct TextArray
{
  enum Roles
  {
    Points,  ///< x y z
    Normals, ///< the active normals
    Colors,  ///< RGB or RGBA, the active scalars
    Plain,   ///< any other array
  };
  Roles Role = Plain;
  std::string Name;         ///< the array's name ("Points" for the points)
  std::vector<int> Columns; ///< the file's columns, one a component
};

/**
 * The arrays the header's `names` make: x y z the points; nx ny nz (also Nx, normal_x,
 * normalx, n_x) Normals; r g b (red green blue) RGB, with a or alpha RGBA; intensity,
 * i or scalar_intensity Intensity; name_0 name_1 .. one array `name`; any other name
 * an array of that name. False, with `error`, without x, y or z or with a name twice.
 */
bool TextLayoutFromHeader(
  const std::vector<std::string>& names, std::vector<TextArray>& arrays, std::string& error);

/**
 * The arrays of a file without a header, from its `columns` values a row (`values`,
 * `rows` rows): 3 x y z; 4 x y z Intensity; 6 x y z and Normals when every value of
 * columns 3-5 is in [-1, 1] and every row of them has unit length (within 0.01), else
 * RGB when they are all integers in 0..255; 7 x y z Intensity and RGB when columns 4-6
 * are integers in 0..255 (the Leica PTS layout); otherwise x y z and one array a
 * column, named column3, column4 ... With no rows, x y z only.
 */
std::vector<TextArray> TextLayoutWithoutHeader(
  const std::vector<double>& values, std::size_t rows, int columns);

/// Are columns first .. first+count-1 of every row integers in 0..255?
bool TextColumnsAreColors(
  const std::vector<double>& values, std::size_t rows, int columns, int first, int count);
} // namespace detail
} // namespace rbfknn

#endif
