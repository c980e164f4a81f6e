// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOPLY.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOPLYHeader.h"
#include "rbfknnSharedOutput.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <set>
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

/// A binary list count (any PLY integer type); false when it is negative.
bool ListCount(const unsigned char* in, int type, bool swap, std::uint64_t& count)
{
  unsigned char bytes[8];
  const int size = PLYTypeSize(type);
  CopyValue(in, bytes, size, swap);
  return WithValueType(type,
    [&](auto zero)
    {
      decltype(zero) value;
      std::memcpy(&value, bytes, sizeof(value));
      if constexpr (std::is_integral<decltype(zero)>::value)
      {
        if (value < 0)
        {
          return false;
        }
        count = static_cast<std::uint64_t>(value);
        return true;
      }
      return false;
    });
}

/// Where one vertex property's values go: a component of an array, or nowhere (lists).
struct Column
{
  const PLYProperty* Property = nullptr;
  vtkDataArray* Array = nullptr;
  int Component = 0;
  unsigned char* First = nullptr; ///< the value of point 0 (Locate() sets it)
  std::size_t Stride = 0;         ///< bytes from one point's value to the next's
  /// Where the values go, computed once: the per-value calls to the array are virtual.
  void Locate()
  {
    // An array of no tuples has no memory: nothing is ever written there.
    auto* first =
      this->Array ? static_cast<unsigned char*>(this->Array->GetVoidPointer(0)) : nullptr;
    if (first)
    {
      const std::size_t size = this->Array->GetDataTypeSize();
      this->Stride = size * this->Array->GetNumberOfComponents();
      this->First = first + this->Component * size;
    }
  }
  unsigned char* Destination(vtkIdType i) const
  {
    return this->First + static_cast<std::size_t>(i) * this->Stride;
  }
};

/// The output being assembled.
struct Cloud
{
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkDataArray> Normals;
  vtkSmartPointer<vtkDataArray> Colors;
  std::vector<vtkSmartPointer<vtkDataArray>> Arrays; ///< point data, in the file's order
  std::vector<Column> Columns;                       ///< one a vertex property
};

/// The indices of the properties `names`: the first `required` scalars of one type
/// that `typeOk` accepts, then those of the rest (optional) that are there and of that
/// type too; empty when a required one is missing or of another type.
template <typename Ok>
std::vector<int> FindSet(
  const PLYElement& v, std::initializer_list<const char*> names, std::size_t required, Ok typeOk)
{
  std::vector<int> found;
  for (const char* name : names)
  {
    const int i = v.Find(name);
    const bool good = i >= 0 && typeOk(v.Properties[i].Type) &&
      (found.empty() || v.Properties[i].Type == v.Properties[found[0]].Type);
    if (!good && found.size() < required)
    {
      return {};
    }
    if (!good)
    {
      break;
    }
    found.push_back(i);
  }
  return found;
}

/// The first of the spellings of a set that the vertex element has.
template <typename Ok>
std::vector<int> FindAnySet(const PLYElement& v,
  std::initializer_list<std::initializer_list<const char*>> spellings, std::size_t required,
  Ok typeOk)
{
  for (const auto& names : spellings)
  {
    std::vector<int> found = FindSet(v, names, required, typeOk);
    if (!found.empty())
    {
      return found;
    }
  }
  return {};
}

/// NAME_0 at property `first` followed by NAME_1 ... of one type: how many (0 if not).
int ComponentRun(const PLYElement& v, std::size_t first, const std::vector<Column>& columns)
{
  const std::string& name = v.Properties[first].Name;
  if (name.size() < 3 || name.compare(name.size() - 2, 2, "_0") != 0)
  {
    return 0;
  }
  const std::string base = name.substr(0, name.size() - 2);
  int k = 1;
  for (std::size_t i = first + 1; i < v.Properties.size(); ++i, ++k)
  {
    const PLYProperty& p = v.Properties[i];
    if (p.IsList || columns[i].Array || p.Type != v.Properties[first].Type ||
      p.Name != base + "_" + std::to_string(k))
    {
      break;
    }
  }
  return k >= 2 ? k : 0;
}

bool MakeColumns(const PLYElement& v, vtkIdType n, Cloud& cloud, std::string& error)
{
  const auto real = [](int t) { return t == VTK_FLOAT || t == VTK_DOUBLE; };
  const auto uchar = [](int t) { return t == VTK_UNSIGNED_CHAR; };
  const int ix = v.Find("x");
  const int iy = v.Find("y");
  const int iz = v.Find("z");
  if (ix < 0 || iy < 0 || iz < 0)
  {
    error = "its vertex element has no x, y and z properties";
    return false;
  }
  const bool single = v.Properties[ix].Type == VTK_FLOAT && v.Properties[iy].Type == VTK_FLOAT &&
    v.Properties[iz].Type == VTK_FLOAT;
  cloud.Points = NewArray(single ? VTK_FLOAT : VTK_DOUBLE, 3, n, "Points");
  cloud.Columns.resize(v.Properties.size());
  const int xyz[3] = { ix, iy, iz };
  for (int c = 0; c < 3; ++c)
  {
    cloud.Columns[xyz[c]].Array = cloud.Points;
    cloud.Columns[xyz[c]].Component = c;
  }
  const std::vector<int> normals =
    FindAnySet(v, { { "nx", "ny", "nz" }, { "normal_x", "normal_y", "normal_z" } }, 3, real);
  if (normals.size() == 3)
  {
    cloud.Normals = NewArray(v.Properties[normals[0]].Type, 3, n, "Normals");
  }
  const std::vector<int> colors = FindAnySet(v,
    { { "red", "green", "blue", "alpha" }, { "r", "g", "b", "a" },
      { "diffuse_red", "diffuse_green", "diffuse_blue", "diffuse_alpha" } },
    3, uchar);
  if (colors.size() >= 3)
  {
    const int k = static_cast<int>(colors.size());
    cloud.Colors = NewArray(VTK_UNSIGNED_CHAR, k, n, k == 3 ? "RGB" : "RGBA");
  }
  for (const auto& set :
    { std::make_pair(&normals, cloud.Normals.Get()), std::make_pair(&colors, cloud.Colors.Get()) })
  {
    for (std::size_t c = 0; set.second && c < set.first->size(); ++c)
    {
      cloud.Columns[(*set.first)[c]].Array = set.second;
      cloud.Columns[(*set.first)[c]].Component = static_cast<int>(c);
    }
  }
  std::set<vtkDataArray*> added; // Normals and colours, added at their first property
  for (std::size_t i = 0; i < v.Properties.size(); ++i)
  {
    const PLYProperty& p = v.Properties[i];
    Column& column = cloud.Columns[i];
    column.Property = &p;
    if (column.Array)
    {
      if (column.Array != cloud.Points && added.insert(column.Array).second)
      {
        cloud.Arrays.push_back(column.Array);
      }
      continue;
    }
    if (p.IsList)
    {
      continue; // its values are skipped
    }
    const int k = ComponentRun(v, i, cloud.Columns);
    const std::string name = k ? p.Name.substr(0, p.Name.size() - 2) : p.Name;
    auto array = NewArray(p.Type, k ? k : 1, n, name.c_str());
    cloud.Arrays.push_back(array);
    for (int c = 0; c < std::max(k, 1); ++c)
    {
      cloud.Columns[i + c].Property = &v.Properties[i + c];
      cloud.Columns[i + c].Array = array;
      cloud.Columns[i + c].Component = c;
    }
    i += std::max(k, 1) - 1;
  }
  for (Column& column : cloud.Columns)
  {
    column.Locate();
  }
  return true;
}

/// a * b + c, saturated at the largest std::uint64_t.
std::uint64_t MultiplyAdd(std::uint64_t a, std::uint64_t b, std::uint64_t c)
{
  const std::uint64_t top = std::numeric_limits<std::uint64_t>::max();
  if (a != 0 && b > top / a)
  {
    return top;
  }
  return a * b > top - c ? top : a * b + c;
}

/// Checks the counts the header declares against the `available` bytes after it,
/// before anything is allocated: binary records at least their scalars' and lists'
/// counts' bytes (exactly, without lists), ASCII values at least a character and a
/// separator each.
bool CheckSizes(const PLYHeader& h, std::size_t available, std::string& error)
{
  const bool ascii = h.Encoding == PLYEncoding::Ascii;
  std::uint64_t least = 0;
  for (const PLYElement& e : h.Elements)
  {
    least = ascii ? MultiplyAdd(e.Count, 2 * e.MinimumValues(), least)
                  : MultiplyAdd(e.Count, e.MinimumRecordBytes(), least);
  }
  const std::uint64_t vertices = h.Elements[h.Find("vertex")].Count;
  if (vertices > static_cast<std::uint64_t>(std::numeric_limits<vtkIdType>::max() / 8))
  {
    error = "its " + std::to_string(vertices) + " vertices are more than this reader can hold";
    return false;
  }
  if (least > static_cast<std::uint64_t>(available) + (ascii ? 1 : 0))
  {
    std::string counts;
    for (const PLYElement& e : h.Elements)
    {
      counts += (counts.empty() ? "" : ", ") + std::to_string(e.Count) + " " + e.Name;
    }
    error = "the header declares " + counts + " (at least " + std::to_string(least) + " bytes of " +
      (ascii ? "ASCII" : "binary") + " data) but the file has only " + std::to_string(available) +
      " bytes after the header";
    return false;
  }
  return true;
}

/// The record loops both encodings share, over the encoding's Property(p, out, error),
/// which reads one value of property p into `out` (or past it, when null).
template <typename Body>
class RecordLoops
{
public:
  /// The vertex records into the columns' arrays.
  bool Vertices(vtkIdType n, const std::vector<Column>& columns, std::string& error)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (const Column& column : columns)
      {
        if (!this->Self().Property(
              *column.Property, column.Array ? column.Destination(i) : nullptr, error))
        {
          error = "vertex " + std::to_string(i) + ": " + error;
          return false;
        }
      }
    }
    return true;
  }

protected:
  /// Every record of `e` read and dropped.
  bool SkipRecords(const PLYElement& e, std::string& error)
  {
    for (std::uint64_t i = 0; i < e.Count && !e.Properties.empty(); ++i)
    {
      for (const PLYProperty& p : e.Properties)
      {
        if (!this->Self().Property(p, nullptr, error))
        {
          error = "element " + e.Name + " " + std::to_string(i) + ": " + error;
          return false;
        }
      }
    }
    return true;
  }

private:
  Body& Self() { return static_cast<Body&>(*this); }
};

/// Reads binary data: element records, a cursor over the bytes after the header.
class BinaryBody : public RecordLoops<BinaryBody>
{
  friend class RecordLoops<BinaryBody>;

public:
  BinaryBody(const unsigned char* data, std::size_t size, bool swap)
    : At(data)
    , End(data + size)
    , Swap(swap)
  {
  }

  /// Skips the records of an element that gives no arrays.
  bool Skip(const PLYElement& e, std::string& error)
  {
    if (!e.HasList())
    {
      // CheckSizes() has checked that these bytes are there.
      this->At += e.Count * e.MinimumRecordBytes();
      return true;
    }
    return this->SkipRecords(e, error);
  }

private:
  /// One property's bytes, its value copied to `out` (unless null).
  bool Property(const PLYProperty& p, unsigned char* out, std::string& error)
  {
    const int size = PLYTypeSize(p.IsList ? p.CountType : p.Type);
    if (this->End - this->At < size)
    {
      error = "the data end in property " + p.Name;
      return false;
    }
    if (!p.IsList)
    {
      if (out)
      {
        CopyValue(this->At, out, size, this->Swap);
      }
      this->At += size;
      return true;
    }
    std::uint64_t count = 0;
    if (!ListCount(this->At, p.CountType, this->Swap, count))
    {
      error = "list " + p.Name + " has a negative count";
      return false;
    }
    this->At += size;
    const std::uint64_t bytes = MultiplyAdd(count, PLYTypeSize(p.Type), 0);
    if (bytes > static_cast<std::uint64_t>(this->End - this->At))
    {
      error = "list " + p.Name + " of " + std::to_string(count) + " values runs past the end";
      return false;
    }
    this->At += bytes;
    return true;
  }

  const unsigned char* At;
  const unsigned char* End;
  bool Swap;
};

/// Reads ASCII data: values separated by blanks and line ends.
class AsciiBody : public RecordLoops<AsciiBody>
{
  friend class RecordLoops<AsciiBody>;

public:
  AsciiBody(const char* data, std::size_t size)
    : At(data)
    , End(data + size)
  {
  }

  bool Skip(const PLYElement& e, std::string& error) { return this->SkipRecords(e, error); }

private:
  static bool Blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  bool Token(const char*& begin, const char*& end)
  {
    while (this->At < this->End && Blank(*this->At))
    {
      ++this->At;
    }
    begin = this->At;
    while (this->At < this->End && !Blank(*this->At))
    {
      ++this->At;
    }
    end = this->At;
    return begin != end;
  }

  /// One value of type `type` into `out` (unless null).
  bool Value(
    int type, const char* name, unsigned char* out, std::uint64_t* count, std::string& error)
  {
    const char* begin = nullptr;
    const char* end = nullptr;
    if (!this->Token(begin, end))
    {
      error = std::string("the data end in property ") + name;
      return false;
    }
    const bool good = WithValueType(type,
      [&](auto zero)
      {
        decltype(zero) value;
        if (!ParseNumber(begin, end, value))
        {
          return false;
        }
        if (out)
        {
          std::memcpy(out, &value, sizeof(value));
        }
        if constexpr (std::is_integral<decltype(zero)>::value)
        {
          if (count)
          {
            *count = value < 0 ? std::numeric_limits<std::uint64_t>::max()
                               : static_cast<std::uint64_t>(value);
          }
        }
        return true;
      });
    if (!good)
    {
      error = "'" + std::string(begin, std::min<std::size_t>(end - begin, 40)) +
        "' is not a value of property " + name + " (" + PLYTypeName(type) + ")";
    }
    return good;
  }

  bool Property(const PLYProperty& p, unsigned char* out, std::string& error)
  {
    if (!p.IsList)
    {
      return this->Value(p.Type, p.Name.c_str(), out, nullptr, error);
    }
    std::uint64_t count = 0;
    if (!this->Value(p.CountType, p.Name.c_str(), nullptr, &count, error))
    {
      return false;
    }
    if (count > static_cast<std::uint64_t>(this->End - this->At))
    {
      error = "list " + p.Name + " of " + std::to_string(count) + " values runs past the end";
      return false;
    }
    for (std::uint64_t k = 0; k < count; ++k)
    {
      if (!this->Value(p.Type, p.Name.c_str(), nullptr, nullptr, error))
      {
        return false;
      }
    }
    return true;
  }

  const char* At;
  const char* End;
};

/// The elements up to the vertex element, skipped; then its records into the columns.
template <typename Body>
bool ReadElements(
  Body& body, const PLYHeader& h, vtkIdType n, const Cloud& cloud, std::string& error)
{
  for (const PLYElement& e : h.Elements)
  {
    if (e.Name == "vertex")
    {
      return body.Vertices(n, cloud.Columns, error);
    }
    if (!body.Skip(e, error))
    {
      return false;
    }
  }
  return false; // not reached: ReadBody() has checked that there is a vertex element
}

bool ReadBody(
  const PLYHeader& h, const std::vector<unsigned char>& bytes, Cloud& cloud, std::string& error)
{
  const int vertex = h.Find("vertex");
  if (vertex < 0)
  {
    error = "it has no vertex element";
    return false;
  }
  const std::size_t available = bytes.size() - h.DataOffset;
  if (!CheckSizes(h, available, error))
  {
    return false;
  }
  const PLYElement& v = h.Elements[vertex];
  const auto n = static_cast<vtkIdType>(v.Count);
  if (!MakeColumns(v, n, cloud, error))
  {
    return false;
  }
  const unsigned char* data = bytes.data() + h.DataOffset;
  if (h.Encoding == PLYEncoding::Ascii)
  {
    AsciiBody body(reinterpret_cast<const char*>(data), available);
    return ReadElements(body, h, n, cloud, error);
  }
  const bool little = h.Encoding == PLYEncoding::BinaryLittleEndian;
  BinaryBody body(data, available, little != HostIsLittleEndian());
  return ReadElements(body, h, n, cloud, error);
}

void AddStrings(vtkFieldData* fd, const char* name, const std::vector<std::string>& lines)
{
  if (lines.empty())
  {
    return;
  }
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  for (const std::string& line : lines)
  {
    array->InsertNextValue(line);
  }
  fd->AddArray(array);
}
} // namespace

bool ReadPLY(const std::string& fileName, vtkPolyData* output, std::string& error)
{
  output->Initialize();
  std::vector<unsigned char> bytes;
  PLYHeader header;
  Cloud cloud;
  try
  {
    if (!LoadFile(fileName, bytes, error) ||
      !ParsePLYHeader(reinterpret_cast<const char*>(bytes.data()), bytes.size(), header, error) ||
      !ReadBody(header, bytes, cloud, error))
    {
      return false;
    }
  }
  catch (const std::bad_alloc&)
  {
    error = "not enough memory for the vertices it holds";
    return false;
  }
  const auto n = cloud.Points->GetNumberOfTuples();
  vtkNew<vtkPoints> points;
  points->SetData(cloud.Points);
  output->SetPoints(points);
  output->SetVerts(MakeVertexCells(n));
  vtkPointData* pd = output->GetPointData();
  for (const auto& array : cloud.Arrays)
  {
    pd->AddArray(array);
  }
  if (cloud.Normals)
  {
    pd->SetNormals(cloud.Normals);
  }
  if (cloud.Colors)
  {
    pd->SetScalars(cloud.Colors);
  }
  AddStrings(output->GetFieldData(), "Comments", header.Comments);
  AddStrings(output->GetFieldData(), "ObjInfo", header.ObjInfo);
  return true;
}

} // namespace detail
} // namespace rbfknn
