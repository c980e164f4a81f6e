// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOPCD.h"

#include "rbfknnIOFile.h"
#include "rbfknnIOLZF.h"
#include "rbfknnIOPCDHeader.h"
#include "rbfknnSharedOutput.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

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

/// The VTK type that stores a field's values unchanged.
int StorageType(char type, int size)
{
  switch (size)
  {
    case 1:
      return type == 'I' ? VTK_SIGNED_CHAR : VTK_UNSIGNED_CHAR;
    case 2:
      return type == 'I' ? VTK_SHORT : VTK_UNSIGNED_SHORT;
    case 4:
      return type == 'F' ? VTK_FLOAT : type == 'I' ? VTK_INT : VTK_UNSIGNED_INT;
    default:
      return type == 'F' ? VTK_DOUBLE : type == 'I' ? VTK_LONG_LONG : VTK_UNSIGNED_LONG_LONG;
  }
}

/// `f(T())` for T the C++ type of a field's values (the type StorageType() names).
template <typename F>
auto WithValueType(char type, int size, F&& f)
{
  return WithVTKType(StorageType(type, size), std::forward<F>(f));
}

/// Where one field's values come from and go to.
struct Column
{
  const PCDField* Field = nullptr;
  vtkDataArray* Array = nullptr;
  int Component = 0;      ///< the field's first component in Array
  bool Packed = false;    ///< rgb, rgba: one 4-byte word to 3 or 4 unsigned chars
  std::size_t Offset = 0; ///< binary: the field's bytes in a record; compressed: its plane
  std::size_t Stride = 0; ///< bytes from one point's values to the next's
  unsigned char* Destination(vtkIdType i, int c) const
  {
    const int components = this->Array->GetNumberOfComponents();
    const int size = this->Array->GetDataTypeSize();
    return static_cast<unsigned char*>(this->Array->GetVoidPointer(0)) +
      (static_cast<std::size_t>(i) * components + this->Component + c) * size;
  }
  void Unpack(vtkIdType i, std::uint32_t word) const
  {
    unsigned char* out = this->Destination(i, 0);
    out[0] = static_cast<unsigned char>(word >> 16);
    out[1] = static_cast<unsigned char>(word >> 8);
    out[2] = static_cast<unsigned char>(word);
    if (this->Array->GetNumberOfComponents() == 4)
    {
      out[3] = static_cast<unsigned char>(word >> 24);
    }
  }
};

/// The output being assembled: its arrays and, field by field, where the values go.
struct Cloud
{
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkDataArray> Normals;
  vtkSmartPointer<vtkDataArray> Colors;
  std::vector<vtkSmartPointer<vtkDataArray>> Arrays; ///< point data, Normals included
  std::vector<Column> Columns;                       ///< one a field, padding left out
};

/// Are the three fields present, one value each, of one floating-point type?
bool IsTriple(const PCDHeader& h, const char* a, const char* b, const char* c, bool* present)
{
  const int i[3] = { h.Find(a), h.Find(b), h.Find(c) };
  *present = i[0] >= 0 && i[1] >= 0 && i[2] >= 0;
  if (!*present)
  {
    return false;
  }
  const PCDField& f = h.Fields[i[0]];
  for (int k : i)
  {
    const PCDField& g = h.Fields[k];
    if (g.Type != 'F' || g.Count != 1 || g.Size != f.Size)
    {
      return false;
    }
  }
  return true;
}

/// The array a non-padding field goes to, and its first component there.
vtkDataArray* ArrayFor(const PCDField& f, vtkIdType n, bool normals, Cloud& cloud, int& component)
{
  static const char* const xyz[] = { "x", "y", "z", "normal_x", "normal_y", "normal_z" };
  for (int k = 0; k < 6; ++k)
  {
    if (f.Name == xyz[k] && (k < 3 || normals))
    {
      component = k % 3;
      return k < 3 ? cloud.Points : cloud.Normals;
    }
  }
  component = 0;
  const bool packed = (f.Name == "rgb" || f.Name == "rgba") && f.Size == 4 && f.Count == 1;
  const char* name = packed ? (f.Name == "rgb" ? "RGB" : "RGBA")
    : f.Name == "curvature" ? "Curvature"
                            : f.Name.c_str();
  auto array = packed ? NewArray(VTK_UNSIGNED_CHAR, f.Name == "rgb" ? 3 : 4, n, name)
                      : NewArray(StorageType(f.Type, f.Size), f.Count, n, name);
  if (packed && !cloud.Colors)
  {
    cloud.Colors = array;
  }
  cloud.Arrays.push_back(array);
  return array;
}

bool MakeColumns(const PCDHeader& h, vtkIdType n, Cloud& cloud, std::string& error)
{
  bool hasPoints = false;
  bool hasNormals = false; // without all three, normal_x .. are arrays of their own
  if (!IsTriple(h, "x", "y", "z", &hasPoints))
  {
    error = hasPoints ? "x, y and z are not floating-point fields of one size and one value each"
                      : "it has no x, y and z fields";
    return false;
  }
  const int pointType = StorageType('F', h.Fields[h.Find("x")].Size);
  cloud.Points = NewArray(pointType, 3, n, "Points");
  const bool normals = IsTriple(h, "normal_x", "normal_y", "normal_z", &hasNormals);
  if (normals)
  {
    cloud.Normals = NewArray(StorageType('F', h.Fields[h.Find("normal_x")].Size), 3, n, "Normals");
    cloud.Arrays.push_back(cloud.Normals);
  }
  const bool compressed = h.Encoding == PCDEncoding::BinaryCompressed;
  std::size_t offset = 0;
  for (const PCDField& f : h.Fields)
  {
    if (!f.IsPadding())
    {
      Column column;
      column.Field = &f;
      column.Array = ArrayFor(f, n, normals, cloud, column.Component);
      column.Packed = column.Array->GetDataType() == VTK_UNSIGNED_CHAR && f.Size == 4;
      column.Offset = offset;
      column.Stride = compressed ? f.Bytes() : h.RecordBytes();
      cloud.Columns.push_back(column);
    }
    offset +=
      compressed ? (f.IsPadding() ? 0 : f.Bytes() * static_cast<std::size_t>(n)) : f.Bytes();
  }
  return true;
}

/// The values of DATA binary (records) or of the decompressed binary_compressed
/// (planes), `data` their first byte, into the columns' arrays.
void CopyBinary(const unsigned char* data, vtkIdType n, const std::vector<Column>& columns)
{
  for (const Column& column : columns)
  {
    const int size = column.Field->Size;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const unsigned char* in = data + column.Offset + static_cast<std::size_t>(i) * column.Stride;
      if (column.Packed)
      {
        std::uint32_t word;
        std::memcpy(&word, in, 4);
        column.Unpack(i, word);
        continue;
      }
      std::memcpy(
        column.Destination(i, 0), in, static_cast<std::size_t>(size) * column.Field->Count);
    }
  }
}

template <typename T>
bool ParseInto(const char* begin, const char* end, unsigned char* out)
{
  T value;
  if (!ParseNumber(begin, end, value))
  {
    return false;
  }
  std::memcpy(out, &value, sizeof(T));
  return true;
}

/// One ASCII value of `column` for point i, component c.
bool StoreText(const char* begin, const char* end, const Column& column, vtkIdType i, int c)
{
  const PCDField& f = *column.Field;
  if (column.Packed)
  {
    // rgb as PCL writes it: a float whose bits are the colour (TYPE F), or the
    // integer of those bits (TYPE U, PCL's ASCII writer).
    std::uint32_t word = 0;
    float asFloat = 0.0f;
    std::int64_t asInteger = 0;
    if (f.Type == 'F' ? !ParseNumber(begin, end, asFloat) : !ParseNumber(begin, end, asInteger))
    {
      return false;
    }
    if (f.Type == 'F')
    {
      std::memcpy(&word, &asFloat, 4);
    }
    else
    {
      word = static_cast<std::uint32_t>(asInteger);
    }
    column.Unpack(i, word);
    return true;
  }
  unsigned char* out = column.Destination(i, c);
  return WithValueType(
    f.Type, f.Size, [&](auto zero) { return ParseInto<decltype(zero)>(begin, end, out); });
}

/// Reads DATA ascii: one line a point, the values separated by spaces or tabs.
class AsciiBody
{
public:
  AsciiBody(const char* data, std::size_t size, const PCDHeader& header, const Cloud& cloud)
    : At(data)
    , End(data + size)
    , Header(header)
  {
    // Each field's column, or none for padding (whose values are skipped).
    std::size_t column = 0;
    for (const PCDField& f : header.Fields)
    {
      this->ByField.push_back(f.IsPadding() ? nullptr : &cloud.Columns[column++]);
    }
  }

  bool Read(vtkIdType n, std::string& error, std::string& warning)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!this->NextLine())
      {
        error = "the data end after " + std::to_string(i) + " of " + std::to_string(n) + " points";
        return false;
      }
      if (!this->Point(i, error))
      {
        error = "point " + std::to_string(i) + " (line " + std::to_string(this->Line) +
          " of the data): " + error;
        return false;
      }
    }
    if (this->NextLine())
    {
      warning = "lines after the last of the " + std::to_string(n) + " points are ignored";
    }
    return true;
  }

private:
  static bool Blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

  /// Moves to the next line with a value; false at the end of the data.
  bool NextLine()
  {
    while (this->At < this->End)
    {
      while (this->At < this->End && Blank(*this->At))
      {
        ++this->At;
      }
      if (this->At < this->End && *this->At != '\n')
      {
        ++this->Line;
        return true;
      }
      ++this->At;
    }
    return false;
  }

  /// The next value of this line, [begin, end); false at the end of the line.
  bool Token(const char*& begin, const char*& end)
  {
    while (this->At < this->End && Blank(*this->At))
    {
      ++this->At;
    }
    begin = this->At;
    while (this->At < this->End && !Blank(*this->At) && *this->At != '\n')
    {
      ++this->At;
    }
    end = this->At;
    return begin != end;
  }

  bool Point(vtkIdType i, std::string& error)
  {
    const char* begin = nullptr;
    const char* end = nullptr;
    for (std::size_t f = 0; f < this->Header.Fields.size(); ++f)
    {
      for (int c = 0; c < this->Header.Fields[f].Count; ++c)
      {
        if (!this->Token(begin, end))
        {
          error = "fewer values than the header's " + std::to_string(this->Header.AsciiValues());
          return false;
        }
        if (this->ByField[f] && !StoreText(begin, end, *this->ByField[f], i, c))
        {
          error = "'" + std::string(begin, std::min<std::size_t>(end - begin, 40)) +
            "' is not a value of field " + this->Header.Fields[f].Name;
          return false;
        }
      }
    }
    if (this->Token(begin, end))
    {
      error = "more values than the header's " + std::to_string(this->Header.AsciiValues());
      return false;
    }
    return true;
  }

  const char* At;
  const char* End;
  const PCDHeader& Header;
  std::vector<const Column*> ByField;
  std::size_t Line = 0;
};

/// a * b <= limit, without overflow.
bool ProductAtMost(std::uint64_t a, std::uint64_t b, std::uint64_t limit)
{
  return a == 0 || b <= limit / a;
}

/// Checks the sizes the header declares against the `available` bytes after it,
/// before anything is allocated.
bool CheckSizes(const PCDHeader& h, const unsigned char* body, std::size_t available,
  std::uint32_t compressed[2], std::string& error)
{
  const std::uint64_t n = h.Points;
  const std::string points = std::to_string(n) + " points";
  if (n > static_cast<std::uint64_t>(std::numeric_limits<vtkIdType>::max() / 8))
  {
    error = "POINTS " + std::to_string(n) + " is more than this reader can hold";
    return false;
  }
  switch (h.Encoding)
  {
    case PCDEncoding::Ascii:
      // At least one character and one separator a value.
      if (!ProductAtMost(n, 2 * h.AsciiValues(), available + 1))
      {
        error = "the header says " + points + " but the file has only " +
          std::to_string(available) + " bytes of ASCII data";
        return false;
      }
      return true;
    case PCDEncoding::Binary:
      if (!ProductAtMost(n, h.RecordBytes(), available))
      {
        error = "the header says " + points + " of " + std::to_string(h.RecordBytes()) +
          " bytes but the file has only " + std::to_string(available) + " bytes of data";
        return false;
      }
      return true;
    default:
      break;
  }
  if (available < 8)
  {
    error = "the binary_compressed data have no sizes";
    return false;
  }
  std::memcpy(compressed, body, 8);
  if (compressed[0] > available - 8)
  {
    error = "the compressed size " + std::to_string(compressed[0]) + " is more than the " +
      std::to_string(available - 8) + " bytes in the file";
    return false;
  }
  if (!ProductAtMost(n, h.PackedRecordBytes(), compressed[1]) ||
    n * h.PackedRecordBytes() != compressed[1])
  {
    error = "the uncompressed size " + std::to_string(compressed[1]) + " is not " + points +
      " of " + std::to_string(h.PackedRecordBytes()) + " bytes";
    return false;
  }
  // An LZF run of 3 bytes gives at most 264: a larger claim is corrupt.
  if (compressed[1] / 88 > compressed[0])
  {
    error = "the uncompressed size " + std::to_string(compressed[1]) + " cannot come from " +
      std::to_string(compressed[0]) + " bytes of LZF";
    return false;
  }
  return true;
}

bool ReadBody(const PCDHeader& h, const std::vector<unsigned char>& bytes, Cloud& cloud,
  std::string& error, std::string& warning)
{
  const unsigned char* body = bytes.data() + h.DataOffset;
  const std::size_t available = bytes.size() - h.DataOffset;
  std::uint32_t compressed[2] = { 0, 0 };
  if (!CheckSizes(h, body, available, compressed, error) ||
    !MakeColumns(h, static_cast<vtkIdType>(h.Points), cloud, error))
  {
    return false;
  }
  const auto n = static_cast<vtkIdType>(h.Points);
  if (h.Encoding == PCDEncoding::Ascii)
  {
    AsciiBody ascii(reinterpret_cast<const char*>(body), available, h, cloud);
    return ascii.Read(n, error, warning);
  }
  if (h.Encoding == PCDEncoding::Binary)
  {
    CopyBinary(body, n, cloud.Columns);
    return true;
  }
  std::vector<unsigned char> planes(compressed[1]);
  if (compressed[1] > 0 &&
    LZFDecompress(body + 8, compressed[0], planes.data(), planes.size(), error) != planes.size())
  {
    error = "the compressed data are corrupt: " +
      (error.empty() ? "they decompress to fewer bytes than declared" : error);
    return false;
  }
  CopyBinary(planes.data(), n, cloud.Columns);
  return true;
}
} // namespace

bool ReadPCD(
  const std::string& fileName, vtkPolyData* output, std::string& error, std::string& warning)
{
  output->Initialize();
  std::vector<unsigned char> bytes;
  PCDHeader header;
  Cloud cloud;
  try
  {
    if (!LoadFile(fileName, bytes, error) ||
      !ParsePCDHeader(reinterpret_cast<const char*>(bytes.data()), bytes.size(), header, error) ||
      !ReadBody(header, bytes, cloud, error, warning))
    {
      return false;
    }
  }
  catch (const std::bad_alloc&)
  {
    error = "not enough memory for the " + std::to_string(header.Points) + " points it holds";
    return false;
  }
  vtkNew<vtkPoints> points;
  points->SetData(cloud.Points);
  output->SetPoints(points);
  output->SetVerts(MakeVertexCells(static_cast<vtkIdType>(header.Points)));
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
  if (header.HasViewpoint)
  {
    AddFieldArray(output->GetFieldData(), "Viewpoint", header.Viewpoint, 7);
    AddFieldArray(output->GetFieldData(), "ScannerPosition", header.Viewpoint, 3);
  }
  return true;
}

namespace
{
// ---------------------------------------------------------------------------------------
// Writing

/// One field to write: its header entry and where its values come from.
struct OutField
{
  PCDField Field;
  vtkSmartPointer<vtkDataArray> Array;
  int Component = 0;   ///< the field's first component in Array
  bool Packed = false; ///< RGB, RGBA: 3 or 4 unsigned chars to one 4-byte word
  const unsigned char* Source(vtkIdType i, int c) const
  {
    return static_cast<const unsigned char*>(this->Array->GetVoidPointer(0)) +
      (static_cast<std::size_t>(i) * this->Array->GetNumberOfComponents() + this->Component + c) *
      this->Array->GetDataTypeSize();
  }
  std::uint32_t Word(vtkIdType i) const
  {
    const unsigned char* in = this->Source(i, 0);
    const std::uint32_t alpha = this->Array->GetNumberOfComponents() == 4 ? in[3] : 255;
    return (alpha << 24) | (std::uint32_t(in[0]) << 16) | (std::uint32_t(in[1]) << 8) | in[2];
  }
};

/// PCD's TYPE for a VTK type, or 0 when it has none.
char PCDType(int vtkType)
{
  switch (vtkType)
  {
    case VTK_FLOAT:
    case VTK_DOUBLE:
      return 'F';
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_SHORT:
    case VTK_INT:
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      return 'I';
    case VTK_UNSIGNED_CHAR:
    case VTK_UNSIGNED_SHORT:
    case VTK_UNSIGNED_INT:
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      return 'U';
    default:
      return 0;
  }
}

/// A field name for an array name: no blanks, not empty, not taken.
void AddFields(std::vector<OutField>& fields, vtkDataArray* array, const char* const names[3])
{
  for (int c = 0; c < 3; ++c)
  {
    OutField f;
    f.Field.Name = names[c];
    f.Field.Type = 'F';
    f.Field.Size = array->GetDataTypeSize();
    f.Array = array;
    f.Component = c;
    fields.push_back(f);
  }
}

/// The fields of `input`: x y z, then its point-data arrays.
std::vector<OutField> OutFields(vtkPointSet* input, bool binary, std::string& warning)
{
  std::vector<OutField> fields;
  vtkSmartPointer<vtkDataArray> points = FloatingPoints(input);
  static const char* const xyz[3] = { "x", "y", "z" };
  static const char* const nxyz[3] = { "normal_x", "normal_y", "normal_z" };
  AddFields(fields, points, xyz);
  std::set<std::string> taken = { "x", "y", "z", "normal_x", "normal_y", "normal_z", "rgb", "rgba",
    "curvature", "_" };
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = pd->GetNormals() ? pd->GetNormals() : pd->GetArray("Normals");
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array || !PCDType(array->GetDataType()) ||
      array->GetNumberOfTuples() < input->GetNumberOfPoints())
    {
      const char* name = pd->GetAbstractArray(a)->GetName();
      warning += std::string(warning.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      continue;
    }
    const std::string name = array->GetName() ? array->GetName() : "";
    const int components = array->GetNumberOfComponents();
    const bool uchar = array->GetDataType() == VTK_UNSIGNED_CHAR;
    if (array == normals && components == 3 && PCDType(array->GetDataType()) == 'F')
    {
      AddFields(fields, array, nxyz);
      continue;
    }
    OutField f;
    f.Array = array;
    f.Field.Count = components;
    f.Field.Size = array->GetDataTypeSize();
    f.Field.Type = PCDType(array->GetDataType());
    if (uchar && ((name == "RGB" && components == 3) || (name == "RGBA" && components == 4)))
    {
      // As PCL: rgb a float's bits in binary and an unsigned integer in ASCII, rgba an
      // unsigned integer.
      f.Packed = true;
      f.Field =
        PCDField{ components == 3 ? "rgb" : "rgba", 4, binary && components == 3 ? 'F' : 'U', 1 };
    }
    else
    {
      f.Field.Name =
        name == "Curvature" && components == 1 ? "curvature" : UniqueName(name, taken);
    }
    fields.push_back(f);
  }
  return fields;
}

template <typename T>
char* Format(char* out, char* end, const unsigned char* in)
{
  T value;
  std::memcpy(&value, in, sizeof(T));
  return std::to_chars(out, end, value).ptr;
}

/// One value as text (the shortest that reads back to the same bits, for floats).
char* FormatValue(char* out, char* end, const unsigned char* in, char type, int size)
{
  return WithValueType(type, size, [&](auto zero) { return Format<decltype(zero)>(out, end, in); });
}

/// One point's record (binary) or line (ASCII), appended to `out`.
void AppendPoint(const std::vector<OutField>& fields, vtkIdType i, bool binary, std::string& out)
{
  char text[64];
  for (const OutField& f : fields)
  {
    if (f.Packed)
    {
      const std::uint32_t word = f.Word(i);
      if (binary)
      {
        out.append(reinterpret_cast<const char*>(&word), 4);
      }
      else
      {
        out.append(text, std::to_chars(text, text + sizeof(text), word).ptr).push_back(' ');
      }
      continue;
    }
    for (int c = 0; c < f.Field.Count; ++c)
    {
      const unsigned char* in = f.Source(i, c);
      if (binary)
      {
        out.append(reinterpret_cast<const char*>(in), f.Field.Size);
      }
      else
      {
        out.append(text, FormatValue(text, text + sizeof(text), in, f.Field.Type, f.Field.Size))
          .push_back(' ');
      }
    }
  }
  if (!binary)
  {
    out.back() = '\n';
  }
}

void SetViewpoint(vtkFieldData* fd, PCDHeader& header)
{
  vtkDataArray* viewpoint = fd ? fd->GetArray("Viewpoint") : nullptr;
  vtkDataArray* position = fd ? fd->GetArray("ScannerPosition") : nullptr;
  if (viewpoint && viewpoint->GetNumberOfValues() == 7)
  {
    for (int k = 0; k < 7; ++k)
    {
      header.Viewpoint[k] = viewpoint->GetComponent(
        k / viewpoint->GetNumberOfComponents(), k % viewpoint->GetNumberOfComponents());
    }
  }
  else if (position && position->GetNumberOfValues() == 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      header.Viewpoint[k] = position->GetComponent(
        k / position->GetNumberOfComponents(), k % position->GetNumberOfComponents());
    }
  }
}
} // namespace

bool WritePCD(vtkPointSet* input, bool binary, const std::string& fileName, std::string& error,
  std::string& warning)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::string skipped;
  const std::vector<OutField> fields = OutFields(input, binary, skipped);
  if (!skipped.empty())
  {
    warning =
      "arrays that are not numeric or have fewer tuples than points are not written: " + skipped;
  }
  PCDHeader header;
  for (const OutField& f : fields)
  {
    header.Fields.push_back(f.Field);
  }
  header.Width = header.Points = static_cast<std::uint64_t>(n);
  header.Encoding = binary ? PCDEncoding::Binary : PCDEncoding::Ascii;
  SetViewpoint(input->GetFieldData(), header);
  std::ofstream out(fileName, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    error = "cannot open the file for writing";
    return false;
  }
  out << FormatPCDHeader(header);
  return WriteInChunks(
    out, n, [&](vtkIdType i, std::string& chunk) { AppendPoint(fields, i, binary, chunk); }, error);
}

} // namespace detail
} // namespace rbfknn
