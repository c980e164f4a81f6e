// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOPLYWrite.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOPLYHeader.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <vector>

namespace rbfknn
{
namespace detail
{
namespace
{
// ---------------------------------------------------------------------------------------
// Writing

/// One property to write: its header entry and where its values come from.
struct OutProperty
{
  PLYProperty Property;
  vtkSmartPointer<vtkDataArray> Array;
  int Component = 0;
  const unsigned char* First = nullptr; ///< the value of point 0
  std::size_t Stride = 0;               ///< bytes from one point's value to the next's
  const unsigned char* Source(vtkIdType i) const
  {
    return this->First + static_cast<std::size_t>(i) * this->Stride;
  }
};

/// The PLY type that holds a VTK type's values unchanged, or 0 (64-bit integers, and
/// what is not a number).
int PLYTypeFor(vtkDataArray* array)
{
  const int type = array->GetDataType();
  if (type == VTK_CHAR)
  {
    return VTK_SIGNED_CHAR;
  }
  if ((type == VTK_LONG || type == VTK_UNSIGNED_LONG) && array->GetDataTypeSize() == 4)
  {
    return type == VTK_LONG ? VTK_INT : VTK_UNSIGNED_INT;
  }
  return PLYTypeSize(type) ? type : 0;
}

/// A property name for an array name: no blanks, not empty, not taken.
void AddProperties(std::vector<OutProperty>& out, vtkDataArray* array, int type,
  const std::vector<std::string>& names)
{
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    OutProperty p;
    p.Property.Name = names[c];
    p.Property.Type = type;
    p.Array = array;
    p.Component = static_cast<int>(c);
    // Computed once: the per-value calls to the array are virtual.
    const std::size_t size = array->GetDataTypeSize();
    p.Stride = size * array->GetNumberOfComponents();
    const auto* first = static_cast<const unsigned char*>(array->GetVoidPointer(0));
    p.First = first ? first + c * size : nullptr; // no memory without tuples
    out.push_back(p);
  }
}

/// The points as float or double (a double copy of other types).
/// The array written as red green blue [alpha]: the active scalars if unsigned char of
/// 3 or 4 components, else such an array named RGB or RGBA.
vtkDataArray* ColorsOf(vtkPointData* pd)
{
  const auto isColor = [](vtkDataArray* a)
  {
    return a && a->GetDataType() == VTK_UNSIGNED_CHAR &&
      (a->GetNumberOfComponents() == 3 || a->GetNumberOfComponents() == 4);
  };
  if (isColor(pd->GetScalars()))
  {
    return pd->GetScalars();
  }
  for (const char* name : { "RGB", "RGBA" })
  {
    vtkDataArray* a = pd->GetArray(name);
    if (isColor(a) && a->GetNumberOfComponents() == (name[3] ? 4 : 3))
    {
      return a;
    }
  }
  return nullptr;
}

/// The properties of `input`: x y z, then its point-data arrays.
std::vector<OutProperty> OutProperties(
  vtkPointSet* input, std::string& skipped, std::string& converted)
{
  std::vector<OutProperty> out;
  vtkSmartPointer<vtkDataArray> points = FloatingPoints(input);
  AddProperties(out, points, points->GetDataType(), { "x", "y", "z" });
  std::set<std::string> taken = { "x", "y", "z", "nx", "ny", "nz", "red", "green", "blue",
    "alpha" };
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = pd->GetNormals() ? pd->GetNormals() : pd->GetArray("Normals");
  if (normals &&
    (normals->GetNumberOfComponents() != 3 ||
      (normals->GetDataType() != VTK_FLOAT && normals->GetDataType() != VTK_DOUBLE)))
  {
    normals = nullptr;
  }
  vtkDataArray* colors = ColorsOf(pd);
  const auto append = [](std::string& list, const char* name)
  { list += std::string(list.empty() ? "" : ", ") + (name ? name : "(unnamed)"); };
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkSmartPointer<vtkDataArray> array = pd->GetArray(a);
    if (!array || array->GetNumberOfTuples() < input->GetNumberOfPoints())
    {
      append(skipped, pd->GetAbstractArray(a)->GetName());
      continue;
    }
    if (array == normals)
    {
      AddProperties(out, array, array->GetDataType(), { "nx", "ny", "nz" });
      continue;
    }
    if (array == colors)
    {
      std::vector<std::string> names = { "red", "green", "blue", "alpha" };
      names.resize(array->GetNumberOfComponents());
      AddProperties(out, array, VTK_UNSIGNED_CHAR, names);
      continue;
    }
    int type = PLYTypeFor(array);
    if (!type)
    {
      append(converted, array->GetName());
      auto copy = vtkSmartPointer<vtkDoubleArray>::New();
      copy->DeepCopy(array);
      array = copy;
      type = VTK_DOUBLE;
    }
    const int components = array->GetNumberOfComponents();
    const std::string base = array->GetName() ? array->GetName() : "";
    std::vector<std::string> names;
    for (int c = 0; c < components; ++c)
    {
      names.push_back(UniqueName(components == 1 ? base : base + "_" + std::to_string(c), taken));
    }
    AddProperties(out, array, type, names);
  }
  return out;
}

/// One point's record (binary, little-endian) or line (ASCII), appended to `out`.
void AppendPoint(
  const std::vector<OutProperty>& properties, vtkIdType i, bool binary, bool swap, std::string& out)
{
  char text[64];
  for (const OutProperty& p : properties)
  {
    const unsigned char* in = p.Source(i);
    const int size = PLYTypeSize(p.Property.Type);
    if (binary)
    {
      unsigned char bytes[8];
      CopyValue(in, bytes, size, swap);
      out.append(reinterpret_cast<const char*>(bytes), size);
      continue;
    }
    // The shortest text that reads back to the same bits.
    char* end = WithValueType(p.Property.Type,
      [&](auto zero)
      {
        decltype(zero) value;
        std::memcpy(&value, in, sizeof(value));
        if constexpr (sizeof(value) == 1)
        {
          return std::to_chars(text, text + sizeof(text), static_cast<int>(value)).ptr;
        }
        else
        {
          return std::to_chars(text, text + sizeof(text), value).ptr;
        }
      });
    out.append(text, end).push_back(' ');
  }
  if (!binary)
  {
    out.back() = '\n';
  }
}

/// The lines of a field-data string array, each on one line.
std::vector<std::string> Lines(vtkFieldData* fd, const char* name)
{
  std::vector<std::string> lines;
  vtkStringArray* array = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  for (vtkIdType k = 0; array && k < array->GetNumberOfValues(); ++k)
  {
    std::string line = array->GetValue(k);
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    lines.push_back(line);
  }
  return lines;
}
} // namespace

bool WritePLY(vtkPointSet* input, bool binary, const std::string& fileName, std::string& error,
  std::string& warning)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::string skipped;
  std::string converted;
  const std::vector<OutProperty> properties = OutProperties(input, skipped, converted);
  if (!skipped.empty())
  {
    warning =
      "arrays that are not numeric or have fewer tuples than points are not written: " + skipped;
  }
  if (!converted.empty())
  {
    warning += std::string(warning.empty() ? "" : "; ") +
      "64-bit integer arrays are written as double (PLY has no 64-bit integers): " + converted;
  }
  PLYHeader header;
  header.Encoding = binary ? PLYEncoding::BinaryLittleEndian : PLYEncoding::Ascii;
  header.Comments = Lines(input->GetFieldData(), "Comments");
  header.ObjInfo = Lines(input->GetFieldData(), "ObjInfo");
  PLYElement vertex;
  vertex.Name = "vertex";
  vertex.Count = static_cast<std::uint64_t>(n);
  for (const OutProperty& p : properties)
  {
    vertex.Properties.push_back(p.Property);
  }
  header.Elements.push_back(vertex);
  std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    error = "cannot open the file for writing";
    return false;
  }
  out << FormatPLYHeader(header);
  const bool swap = !HostIsLittleEndian();
  return WriteInChunks(
    out, n,
    [&](vtkIdType i, std::string& chunk) { AppendPoint(properties, i, binary, swap, chunk); },
    error);
}

} // namespace detail
} // namespace rbfknn
