// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOText.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOTextLayout.h"
#include "rbfknnSharedOutput.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <set>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rbfknn
{
namespace detail
{
namespace
{
// ---------------------------------------------------------------------------------------
// Reading

/// The rows of numbers of a file, with its header's names and PTS counts.
struct TextTable
{
  std::vector<std::string> Names; ///< the header's, empty without one
  std::size_t HeaderLine = 0;
  std::vector<double> Values; ///< row by row
  std::size_t Rows = 0;
  int Columns = 0;
  std::size_t Declared = 0; ///< the sum of the PTS count lines
  bool Counted = false;     ///< has a count line
};

/// A field as an error message quotes it: short and printable.
std::string Quote(std::string_view field)
{
  std::string out(field.substr(0, 40));
  for (char& c : out)
  {
    c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return "'" + out + (field.size() > 40 ? "...'" : "'");
}

bool IsComment(std::string_view line)
{
  return line.rfind('#', 0) == 0 || line.rfind("//", 0) == 0;
}

/// Reads the lines of a text into a TextTable, one row of numbers at a time.
class TextParser
{
public:
  explicit TextParser(TextTable& table)
    : Table(table)
  {
  }

  bool Line(std::string_view line, std::size_t number, std::string& error)
  {
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
    {
      line.remove_prefix(1);
    }
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
    {
      line.remove_suffix(1);
    }
    std::size_t count = 0;
    if (line.empty())
    {
      return true;
    }
    if (this->Table.Rows == 0 && this->Table.Names.empty() &&
      ParseTextHeader(line, this->Table.Names))
    {
      // A header without x y z is refused here, before its rows are parsed.
      this->Table.HeaderLine = number;
      std::vector<TextArray> layout;
      if (!TextLayoutFromHeader(this->Table.Names, layout, error))
      {
        error = "line " + std::to_string(number) + ": " + error;
        return false;
      }
      return true;
    }
    if (IsComment(line))
    {
      return true;
    }
    if (IsTextCountLine(line, count))
    {
      this->Table.Declared += count;
      this->Table.Counted = true;
      return true;
    }
    return this->Row(line, number, error);
  }

private:
  bool Row(std::string_view line, std::size_t number, std::string& error)
  {
    TextTable& t = this->Table;
    // The message's prefix, made only on an error: this runs once a row.
    const auto where = [number] { return "line " + std::to_string(number) + ": "; };
    if (t.Rows == 0)
    {
      this->Separator = DetectTextSeparator(line);
    }
    SplitTextLine(line, this->Separator, this->Fields);
    const int n = static_cast<int>(this->Fields.size());
    if (t.Rows == 0)
    {
      if (n < 3)
      {
        error = where() + std::to_string(n) + " value(s), not the 3 or more of x y z";
        return false;
      }
      if (!t.Names.empty() && static_cast<int>(t.Names.size()) != n)
      {
        error = where() + std::to_string(n) + " values but the header (line " +
          std::to_string(t.HeaderLine) + ") names " + std::to_string(t.Names.size()) + " columns";
        return false;
      }
      t.Columns = n;
      this->FirstRow = number;
    }
    else if (n != t.Columns)
    {
      error = where() + std::to_string(n) + " values but line " + std::to_string(this->FirstRow) +
        " has " + std::to_string(t.Columns);
      return false;
    }
    const bool decimalComma = this->Separator == TextSeparator::Semicolon;
    for (std::string_view field : this->Fields)
    {
      double value = 0.0;
      if (!ParseTextNumber(field, decimalComma, value))
      {
        error = where() + Quote(field) + " is not a number";
        return false;
      }
      t.Values.push_back(value);
    }
    ++t.Rows;
    return true;
  }

  TextTable& Table;
  TextSeparator Separator = TextSeparator::Blanks;
  std::vector<std::string_view> Fields;
  std::size_t FirstRow = 0;
};

bool LoadText(const std::string& fileName, std::string& text, std::string& error)
{
  if (!LoadFile(fileName, text, error))
  {
    return false;
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos)
  {
    const auto line = 1 + std::count(text.begin(), text.begin() + nul, '\n');
    error = "line " + std::to_string(line) + " has a NUL byte: the file is binary, not text";
    return false;
  }
  return true;
}

bool ParseTable(const std::string& text, TextTable& table, std::string& error)
{
  TextParser parser(table);
  std::size_t number = 1;
  // A UTF-8 byte order mark, as spreadsheets on Windows write it, is not a name.
  const std::size_t bom = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (std::size_t start = bom; start < text.size(); ++number)
  {
    std::size_t stop = text.find('\n', start);
    stop = stop == std::string::npos ? text.size() : stop;
    if (!parser.Line(std::string_view(text).substr(start, stop - start), number, error))
    {
      return false;
    }
    start = stop + 1;
  }
  if (table.Rows == 0)
  {
    error = text.empty()    ? "the file is empty"
      : table.Names.empty() ? "it holds no rows of numbers"
                            : "it has a header but no rows of numbers";
    return false;
  }
  return true;
}

/// Does float keep `v`: does the shortest text of float(v) read back as v?
bool FloatKeeps(double v)
{
  if (!std::isfinite(v))
  {
    return true;
  }
  const float f = static_cast<float>(v);
  if (!std::isfinite(f))
  {
    return false;
  }
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), f).ptr;
  double back = 0.0;
  std::from_chars(text, end, back);
  return back == v;
}

/// The VTK type that holds the values of `array`'s columns.
int StorageType(const TextTable& t, const TextArray& array)
{
  bool floatKeeps = true;
  bool bytes = array.Role == TextArray::Colors;
  bool shorts = bytes;
  for (std::size_t r = 0; r < t.Rows; ++r)
  {
    for (int c : array.Columns)
    {
      const double v = t.Values[r * t.Columns + c];
      const bool integer = v == std::floor(v) && v >= 0.0;
      bytes = bytes && integer && v <= 255.0;
      shorts = shorts && integer && v <= 65535.0;
      floatKeeps = floatKeeps && FloatKeeps(v);
    }
    if (!floatKeeps && !shorts)
    {
      break;
    }
  }
  return bytes   ? VTK_UNSIGNED_CHAR
    : shorts     ? VTK_UNSIGNED_SHORT
    : floatKeeps ? VTK_FLOAT
                 : VTK_DOUBLE;
}

template <typename T>
void Fill(const TextTable& t, const TextArray& array, T* out)
{
  const std::size_t components = array.Columns.size();
  for (std::size_t r = 0; r < t.Rows; ++r)
  {
    for (std::size_t k = 0; k < components; ++k)
    {
      out[r * components + k] = static_cast<T>(t.Values[r * t.Columns + array.Columns[k]]);
    }
  }
}

vtkSmartPointer<vtkDataArray> MakeArray(const TextTable& t, const TextArray& array)
{
  const int type = StorageType(t, array);
  auto out = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  out->SetNumberOfComponents(static_cast<int>(array.Columns.size()));
  out->SetNumberOfTuples(static_cast<vtkIdType>(t.Rows));
  if (out->GetNumberOfTuples() != static_cast<vtkIdType>(t.Rows))
  {
    throw std::bad_alloc(); // VTK could not allocate it (and said so)
  }
  out->SetName(array.Name.c_str());
  void* data = out->GetVoidPointer(0);
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      Fill(t, array, static_cast<unsigned char*>(data));
      break;
    case VTK_UNSIGNED_SHORT:
      Fill(t, array, static_cast<unsigned short*>(data));
      break;
    case VTK_FLOAT:
      Fill(t, array, static_cast<float*>(data));
      break;
    default:
      Fill(t, array, static_cast<double*>(data));
  }
  return out;
}

void Assemble(const TextTable& t, const std::vector<TextArray>& layout, vtkPolyData* output)
{
  vtkPointData* pd = output->GetPointData();
  for (const TextArray& a : layout)
  {
    vtkSmartPointer<vtkDataArray> array = MakeArray(t, a);
    if (a.Role == TextArray::Points)
    {
      vtkNew<vtkPoints> points;
      points->SetData(array);
      output->SetPoints(points);
      continue;
    }
    pd->AddArray(array);
    if (a.Role == TextArray::Normals)
    {
      pd->SetNormals(array);
    }
    else if (a.Role == TextArray::Colors && !pd->GetScalars())
    {
      pd->SetScalars(array);
    }
  }
  output->SetVerts(MakeVertexCells(static_cast<vtkIdType>(t.Rows)));
}
} // namespace

bool ReadText(
  const std::string& fileName, vtkPolyData* output, std::string& error, std::string& warning)
{
  output->Initialize();
  TextTable table;
  try
  {
    std::string text;
    if (!LoadText(fileName, text, error) || !ParseTable(text, table, error))
    {
      return false;
    }
    std::vector<TextArray> layout;
    if (table.Names.empty())
    {
      layout = TextLayoutWithoutHeader(table.Values, table.Rows, table.Columns);
    }
    else
    {
      TextLayoutFromHeader(table.Names, layout, error); // checked by the parser
    }
    Assemble(table, layout, output);
  }
  catch (const std::bad_alloc&)
  {
    output->Initialize();
    error = "not enough memory for its " + std::to_string(table.Rows) + " rows";
    return false;
  }
  if (table.Counted && table.Declared != table.Rows)
  {
    warning = "the count line says " + std::to_string(table.Declared) + " points but " +
      std::to_string(table.Rows) + " rows follow; all " + std::to_string(table.Rows) + " are read";
  }
  return true;
}

namespace
{
// ---------------------------------------------------------------------------------------
// Writing

/// One column to write: a component of an array.
struct OutColumn
{
  vtkDataArray* Array = nullptr;
  int Component = 0;
};

/// An array name as a header can hold it: no blanks, separators, quotes or slashes.
std::string CleanName(std::string name)
{
  name = name.empty() ? "array" : name;
  for (char& c : name)
  {
    const auto u = static_cast<unsigned char>(c);
    c = (u >= 128 || std::isgraph(u)) && !std::strchr(",;\"'#/", c) ? c : '_';
  }
  double number = 0.0;
  if (ParseTextNumber(name, false, number))
  {
    name = "_" + name; // a name that reads as a number would make the header a row
  }
  return name;
}

/// The names the reader matches, lower case: they stay the writer's own.
std::set<std::string> ReservedNames()
{
  return { "x", "y", "z", "nx", "ny", "nz", "normal_x", "normal_y", "normal_z", "normalx",
    "normaly", "normalz", "n_x", "n_y", "n_z", "r", "g", "b", "a", "red", "green", "blue", "alpha",
    "i" };
}

/**
 * The column names of `array`: its name for one component, name_0 name_1 .. for more,
 * so that the reader makes the same arrays again. A name is not taken if the reader
 * would match it to a taken one (TextMatchName()), and a one-component name never
 * looks like a component (`v_0`, `v_1`), which the reader would join; `-2`, `-3` ..
 * make a name unique without looking like one.
 */
std::vector<std::string> ColumnNames(vtkDataArray* array, std::set<std::string>& taken)
{
  std::string base = CleanName(array->GetName() ? array->GetName() : "");
  const int components = array->GetNumberOfComponents();
  std::string prefix;
  int k = 0;
  while (components == 1 && TextComponentName(base, prefix, k))
  {
    base += "_";
  }
  auto name = [&](const std::string& stem, int c)
  { return components == 1 ? stem : stem + "_" + std::to_string(c); };
  auto free = [&](const std::string& stem)
  {
    for (int c = 0; c < components; ++c)
    {
      if (taken.count(TextMatchName(name(stem, c))))
      {
        return false;
      }
    }
    return true;
  };
  std::string stem = base;
  for (int n = 2; !free(stem); ++n)
  {
    stem = base + "-" + std::to_string(n);
  }
  std::vector<std::string> names;
  for (int c = 0; c < components; ++c)
  {
    names.push_back(name(stem, c));
    taken.insert(TextMatchName(names.back()));
  }
  return names;
}

void AddColumns(std::vector<OutColumn>& columns, std::vector<std::string>& names,
  vtkDataArray* array, std::initializer_list<const char*> columnNames)
{
  int c = 0;
  for (const char* name : columnNames)
  {
    columns.push_back(OutColumn{ array, c++ });
    names.emplace_back(name);
  }
}

/// Is `array` the colours: unsigned char RGB, RGBA or 3-4 component active scalars?
bool IsColors(vtkDataArray* array, vtkPointData* pd)
{
  const int n = array->GetNumberOfComponents();
  const std::string name = array->GetName() ? array->GetName() : "";
  return array->GetDataType() == VTK_UNSIGNED_CHAR &&
    ((name == "RGB" && n == 3) || (name == "RGBA" && n == 4) ||
      (array == pd->GetScalars() && (n == 3 || n == 4)));
}

/// The columns of `input`: x y z, then its point-data arrays.
vtkSmartPointer<vtkDataArray> OutColumns(vtkPointSet* input, std::vector<OutColumn>& columns,
  std::vector<std::string>& names, std::string& skipped)
{
  vtkSmartPointer<vtkDataArray> points = FloatingPoints(input);
  AddColumns(columns, names, points, { "x", "y", "z" });
  std::set<std::string> taken = ReservedNames();
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = pd->GetNormals() ? pd->GetNormals() : pd->GetArray("Normals");
  bool haveNormals = false;
  bool haveColors = false;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array || array->GetNumberOfTuples() < input->GetNumberOfPoints())
    {
      const char* name = pd->GetAbstractArray(a)->GetName();
      skipped += std::string(skipped.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      continue;
    }
    const int components = array->GetNumberOfComponents();
    if (!haveNormals && array == normals && components == 3 &&
      (array->GetDataType() == VTK_FLOAT || array->GetDataType() == VTK_DOUBLE))
    {
      AddColumns(columns, names, array, { "nx", "ny", "nz" });
      haveNormals = true;
      continue;
    }
    if (!haveColors && IsColors(array, pd))
    {
      AddColumns(columns, names, array, { "r", "g", "b", "a" });
      if (components == 3)
      {
        columns.pop_back();
        names.pop_back();
      }
      haveColors = true;
      continue;
    }
    const std::vector<std::string> arrayNames = ColumnNames(array, taken);
    for (int c = 0; c < components; ++c)
    {
      columns.push_back(OutColumn{ array, c });
      names.push_back(arrayNames[c]);
    }
  }
  return points;
}

template <typename T>
char* Format(char* out, char* end, const void* data, vtkIdType index)
{
  const T value = static_cast<const T*>(data)[index];
  if constexpr (std::is_floating_point<T>::value)
  {
    return std::to_chars(out, end, value).ptr;
  }
  else if constexpr (std::is_signed<T>::value)
  {
    return std::to_chars(out, end, static_cast<long long>(value)).ptr;
  }
  else
  {
    return std::to_chars(out, end, static_cast<unsigned long long>(value)).ptr;
  }
}

/// Component c of tuple i of `array` as text (floats: the shortest that reads back).
char* FormatValue(char* out, char* end, vtkDataArray* array, vtkIdType i, int c)
{
  const vtkIdType index = i * array->GetNumberOfComponents() + c;
  const void* data = array->GetVoidPointer(0);
  switch (array->GetDataType())
  {
    vtkTemplateMacro(return Format<VTK_TT>(out, end, data, index));
    default:
      return std::to_chars(out, end, array->GetComponent(i, c)).ptr;
  }
}
} // namespace

bool WriteText(vtkPointSet* input, char separator, const std::string& fileName, std::string& error,
  std::string& warning)
{
  std::vector<OutColumn> columns;
  std::vector<std::string> names;
  std::string skipped;
  const vtkSmartPointer<vtkDataArray> points = OutColumns(input, columns, names, skipped);
  if (!skipped.empty())
  {
    warning =
      "arrays that are not numeric or have fewer tuples than points are not written: " + skipped;
  }
  std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    error = "cannot open the file for writing";
    return false;
  }
  std::string chunk;
  for (const std::string& name : names)
  {
    chunk.append(name).push_back(separator);
  }
  chunk.back() = '\n';
  const vtkIdType n = input->GetNumberOfPoints();
  char text[64];
  for (vtkIdType i = 0; i < n && out; ++i)
  {
    for (const OutColumn& column : columns)
    {
      chunk.append(text, FormatValue(text, text + sizeof(text), column.Array, i, column.Component))
        .push_back(separator);
    }
    chunk.back() = '\n';
    if (chunk.size() > (1 << 20))
    {
      out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
  out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  out.close();
  if (!out)
  {
    error = "cannot write the file (disk full?)";
    return false;
  }
  return true;
}

} // namespace detail
} // namespace rbfknn
