// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOTextLayout.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace rbfknn
{
namespace detail
{
namespace
{
bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view Trim(std::string_view s)
{
  while (!s.empty() && IsBlank(s.front()))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && IsBlank(s.back()))
  {
    s.remove_suffix(1);
  }
  return s;
}

std::string Lower(std::string_view s)
{
  std::string out(s);
  for (char& c : out)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

/// A header name without its quotes.
std::string Unquote(std::string_view s)
{
  s = Trim(s);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
  {
    s = Trim(s.substr(1, s.size() - 2));
  }
  return std::string(s);
}

} // namespace

std::string TextMatchName(const std::string& name)
{
  std::string lower = Lower(name);
  if (lower.rfind("scalar_", 0) == 0 && lower.size() > 7)
  {
    lower.erase(0, 7);
  }
  return lower;
}

bool TextComponentName(const std::string& name, std::string& prefix, int& k)
{
  const std::size_t underscore = name.rfind('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size() ||
    name.size() - underscore > 3)
  {
    return false;
  }
  const char* begin = name.data() + underscore + 1;
  const char* end = name.data() + name.size();
  const auto result = std::from_chars(begin, end, k);
  prefix = name.substr(0, underscore);
  return result.ec == std::errc() && result.ptr == end;
}

namespace
{
/// Finds the first of the spelling groups whose names are all in `index`.
bool FindGroup(const std::map<std::string, int>& index,
  std::initializer_list<std::initializer_list<const char*>> spellings, std::vector<int>& columns)
{
  for (const auto& group : spellings)
  {
    columns.clear();
    for (const char* name : group)
    {
      const auto it = index.find(name);
      if (it == index.end())
      {
        break;
      }
      columns.push_back(it->second);
    }
    if (columns.size() == group.size())
    {
      return true;
    }
  }
  columns.clear();
  return false;
}

bool IsUnitRow(const double* v)
{
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return std::abs(length - 1.0) <= 0.01;
}
} // namespace

TextSeparator DetectTextSeparator(std::string_view line)
{
  if (line.find(';') != std::string_view::npos)
  {
    return TextSeparator::Semicolon;
  }
  return line.find(',') != std::string_view::npos ? TextSeparator::Comma : TextSeparator::Blanks;
}

void SplitTextLine(
  std::string_view line, TextSeparator separator, std::vector<std::string_view>& fields)
{
  fields.clear();
  if (separator == TextSeparator::Blanks)
  {
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && IsBlank(line[i]))
      {
        ++i;
      }
      const std::size_t start = i;
      while (i < line.size() && !IsBlank(line[i]))
      {
        ++i;
      }
      if (i > start)
      {
        fields.push_back(line.substr(start, i - start));
      }
    }
    return;
  }
  const char mark = separator == TextSeparator::Comma ? ',' : ';';
  std::size_t start = 0;
  for (;;)
  {
    const std::size_t stop = line.find(mark, start);
    fields.push_back(
      Trim(line.substr(start, stop == std::string_view::npos ? stop : stop - start)));
    if (stop == std::string_view::npos)
    {
      break;
    }
    start = stop + 1;
  }
  // Some spreadsheets end every row with a separator.
  if (fields.size() > 1 && fields.back().empty())
  {
    fields.pop_back();
  }
}

bool ParseTextNumber(std::string_view text, bool decimalComma, double& value)
{
  if (!text.empty() && text.front() == '+')
  {
    text.remove_prefix(1);
  }
  if (text.empty() || text.front() == '+' || text.size() > 64)
  {
    return false;
  }
  char copy[64];
  if (decimalComma && text.find(',') != std::string_view::npos)
  {
    std::replace_copy(text.begin(), text.end(), copy, ',', '.');
    text = std::string_view(copy, text.size());
  }
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end)
  {
    // Beyond double's range: strtod's infinity or zero, as a C reader gets.
    value = std::strtod(std::string(text).c_str(), nullptr);
    return true;
  }
  return result.ec == std::errc() && result.ptr == end;
}

bool IsTextCountLine(std::string_view line, std::size_t& count)
{
  line = Trim(line);
  const char* end = line.data() + line.size();
  unsigned long long value = 0;
  const auto result = std::from_chars(line.data(), end, value);
  count = static_cast<std::size_t>(value);
  return !line.empty() && result.ec == std::errc() && result.ptr == end;
}

bool ParseTextHeader(std::string_view line, std::vector<std::string>& names)
{
  names.clear();
  line = Trim(line);
  bool commented = false;
  if (line.rfind("//", 0) == 0 || line.rfind('#', 0) == 0)
  {
    line.remove_prefix(line[0] == '#' ? 1 : 2);
    commented = true;
  }
  std::vector<std::string_view> fields;
  SplitTextLine(line, DetectTextSeparator(line), fields);
  bool named = false;
  std::set<std::string> lower;
  for (std::string_view field : fields)
  {
    double value = 0.0;
    named = named || (!field.empty() && !ParseTextNumber(field, false, value));
    names.push_back(Unquote(field));
    lower.insert(Lower(names.back()));
  }
  const bool xyz = lower.count("x") && lower.count("y") && lower.count("z");
  if (!named || (commented && !xyz))
  {
    names.clear();
    return false;
  }
  return true;
}

bool TextLayoutFromHeader(
  const std::vector<std::string>& names, std::vector<TextArray>& arrays, std::string& error)
{
  arrays.clear();
  std::map<std::string, int> index;
  for (int c = 0; c < static_cast<int>(names.size()); ++c)
  {
    const std::string match = TextMatchName(names[c]);
    if (!match.empty() && !index.emplace(match, c).second)
    {
      error = "the header names the column '" + names[c] + "' twice";
      return false;
    }
  }
  std::vector<int> columns;
  if (!FindGroup(index, { { "x", "y", "z" } }, columns))
  {
    error = "the header names no x, y and z columns";
    return false;
  }
  std::vector<bool> used(names.size(), false);
  std::set<std::string> taken;
  auto add = [&](TextArray::Roles role, const std::string& name)
  {
    // Point data keeps one array a name: a second `Normals` or `foo` gets a suffix.
    std::string unique = name;
    for (int k = 2; !taken.insert(unique).second; ++k)
    {
      unique = name + "_" + std::to_string(k);
    }
    arrays.push_back(TextArray{ role, unique, columns });
    for (int c : columns)
    {
      used[c] = true;
    }
  };
  add(TextArray::Points, "Points");
  if (FindGroup(index,
        { { "nx", "ny", "nz" }, { "normal_x", "normal_y", "normal_z" },
          { "normalx", "normaly", "normalz" }, { "n_x", "n_y", "n_z" } },
        columns))
  {
    add(TextArray::Normals, "Normals");
  }
  if (FindGroup(index, { { "r", "g", "b" }, { "red", "green", "blue" } }, columns))
  {
    std::vector<int> alpha;
    if (FindGroup(index, { { "a" }, { "alpha" } }, alpha))
    {
      columns.push_back(alpha[0]);
    }
    add(TextArray::Colors, columns.size() == 4 ? "RGBA" : "RGB");
  }
  if (FindGroup(index, { { "intensity" }, { "i" } }, columns))
  {
    add(TextArray::Plain, "Intensity");
  }
  for (int c = 0; c < static_cast<int>(names.size()); ++c)
  {
    if (used[c])
    {
      continue;
    }
    // name_0 name_1 ...: the components of one array, as the writer names them.
    std::string prefix;
    int k = 0;
    columns = { c };
    if (TextComponentName(names[c], prefix, k) && k == 0)
    {
      std::string next;
      while (c + static_cast<int>(columns.size()) < static_cast<int>(names.size()) &&
        !used[c + columns.size()] && TextComponentName(names[c + columns.size()], next, k) &&
        next == prefix && k == static_cast<int>(columns.size()))
      {
        columns.push_back(c + static_cast<int>(columns.size()));
      }
    }
    const std::string name = columns.size() > 1 ? prefix
      : names[c].empty()                        ? "column" + std::to_string(c)
                                                : names[c];
    add(TextArray::Plain, name);
  }
  return true;
}

bool TextColumnsAreColors(
  const std::vector<double>& values, std::size_t rows, int columns, int first, int count)
{
  for (std::size_t r = 0; r < rows; ++r)
  {
    for (int c = first; c < first + count; ++c)
    {
      const double v = values[r * columns + c];
      if (!(v >= 0.0 && v <= 255.0) || v != std::floor(v))
      {
        return false;
      }
    }
  }
  return true;
}

std::vector<TextArray> TextLayoutWithoutHeader(
  const std::vector<double>& values, std::size_t rows, int columns)
{
  std::vector<TextArray> arrays;
  arrays.push_back(TextArray{ TextArray::Points, "Points", { 0, 1, 2 } });
  int next = 3;
  if (columns == 4 || (columns == 7 && TextColumnsAreColors(values, rows, columns, 4, 3)))
  {
    arrays.push_back(TextArray{ TextArray::Plain, "Intensity", { 3 } });
    next = 4;
  }
  if (columns == 6)
  {
    bool normals = rows > 0;
    for (std::size_t r = 0; r < rows && normals; ++r)
    {
      const double* v = values.data() + r * columns + 3;
      normals =
        std::abs(v[0]) <= 1.0 && std::abs(v[1]) <= 1.0 && std::abs(v[2]) <= 1.0 && IsUnitRow(v);
    }
    if (normals)
    {
      arrays.push_back(TextArray{ TextArray::Normals, "Normals", { 3, 4, 5 } });
      next = 6;
    }
  }
  if ((columns == 6 || columns == 7) && next + 3 == columns &&
    TextColumnsAreColors(values, rows, columns, next, 3))
  {
    arrays.push_back(TextArray{ TextArray::Colors, "RGB", { next, next + 1, next + 2 } });
    next += 3;
  }
  for (int c = next; c < columns; ++c)
  {
    arrays.push_back(TextArray{ TextArray::Plain, "column" + std::to_string(c), { c } });
  }
  return arrays;
}
} // namespace detail
} // namespace rbfknn
