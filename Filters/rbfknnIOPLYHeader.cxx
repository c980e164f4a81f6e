// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOPLYHeader.h"

#include "vtkType.h"

#include <charconv>
#include <cstring>
#include <set>
#include <sstream>

namespace rbfknn
{
namespace detail
{
namespace
{
struct TypeName
{
  const char* Name;
  int Type;
};

// The first spelling of each type is the one the writer uses.
constexpr TypeName TypeNames[] = { { "char", VTK_SIGNED_CHAR }, { "uchar", VTK_UNSIGNED_CHAR },
  { "short", VTK_SHORT }, { "ushort", VTK_UNSIGNED_SHORT }, { "int", VTK_INT },
  { "uint", VTK_UNSIGNED_INT }, { "float", VTK_FLOAT }, { "double", VTK_DOUBLE },
  { "int8", VTK_SIGNED_CHAR }, { "uint8", VTK_UNSIGNED_CHAR }, { "int16", VTK_SHORT },
  { "uint16", VTK_UNSIGNED_SHORT }, { "int32", VTK_INT }, { "uint32", VTK_UNSIGNED_INT },
  { "float32", VTK_FLOAT }, { "float64", VTK_DOUBLE } };

int TypeOf(const std::string& name)
{
  for (const TypeName& t : TypeNames)
  {
    if (name == t.Name)
    {
      return t.Type;
    }
  }
  return 0;
}

/// The words of a line (blanks and tabs separate them).
std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}

/// What follows the keyword on a comment or obj_info line.
std::string Rest(const std::string& line, std::size_t keyword)
{
  std::size_t start = keyword;
  while (start < line.size() && (line[start] == ' ' || line[start] == '\t'))
  {
    ++start;
  }
  return line.substr(start);
}

bool ParseProperty(const std::vector<std::string>& w, PLYHeader& header,
  std::set<std::string>& names, std::string& error)
{
  if (header.Elements.empty())
  {
    error = "a property comes before any element";
    return false;
  }
  PLYProperty p;
  const bool list = w.size() >= 2 && w[1] == "list";
  if (w.size() != (list ? 5u : 3u))
  {
    error = "a property line is not 'property TYPE NAME' or 'property list TYPE TYPE NAME'";
    return false;
  }
  p.IsList = list;
  p.Type = TypeOf(w[list ? 3 : 1]);
  p.CountType = list ? TypeOf(w[2]) : 0;
  p.Name = w.back();
  if (!p.Type || (list && !p.CountType))
  {
    error = "unknown type '" + (list && !p.CountType ? w[2] : w[list ? 3 : 1]) + "' of property " +
      p.Name;
    return false;
  }
  if (list && (p.CountType == VTK_FLOAT || p.CountType == VTK_DOUBLE))
  {
    error = "the count of list " + p.Name + " is not of an integer type";
    return false;
  }
  if (!names.insert(p.Name).second)
  {
    error = "property " + p.Name + " appears twice in element " + header.Elements.back().Name;
    return false;
  }
  header.Elements.back().Properties.push_back(p);
  return true;
}

bool ParseElement(const std::vector<std::string>& w, PLYHeader& header, std::string& error)
{
  std::uint64_t count = 0;
  const char* begin = w.size() == 3 ? w[2].data() : nullptr;
  const char* end = begin ? begin + w[2].size() : nullptr;
  const auto result = begin ? std::from_chars(begin, end, count) : std::from_chars_result{};
  if (!begin || result.ec != std::errc() || result.ptr != end)
  {
    error = "an element line is not 'element NAME COUNT' with COUNT a non-negative integer";
    return false;
  }
  for (const PLYElement& e : header.Elements)
  {
    if (e.Name == w[1])
    {
      error = "element " + w[1] + " appears twice";
      return false;
    }
  }
  PLYElement e;
  e.Name = w[1];
  e.Count = count;
  header.Elements.push_back(e);
  return true;
}

bool ParseFormat(const std::vector<std::string>& w, PLYHeader& header, std::string& error)
{
  if (w.size() != 3 || (w[2] != "1.0" && w[2] != "1"))
  {
    error = "the format line is not 'format ENCODING 1.0'";
    return false;
  }
  if (w[1] == "ascii")
  {
    header.Encoding = PLYEncoding::Ascii;
  }
  else if (w[1] == "binary_little_endian")
  {
    header.Encoding = PLYEncoding::BinaryLittleEndian;
  }
  else if (w[1] == "binary_big_endian")
  {
    header.Encoding = PLYEncoding::BinaryBigEndian;
  }
  else
  {
    error = "unknown format '" + w[1] + "'";
    return false;
  }
  return true;
}
} // namespace

bool PLYElement::HasList() const
{
  for (const PLYProperty& p : this->Properties)
  {
    if (p.IsList)
    {
      return true;
    }
  }
  return false;
}

std::size_t PLYElement::MinimumRecordBytes() const
{
  std::size_t bytes = 0;
  for (const PLYProperty& p : this->Properties)
  {
    bytes += PLYTypeSize(p.IsList ? p.CountType : p.Type);
  }
  return bytes;
}

std::size_t PLYElement::MinimumValues() const
{
  return this->Properties.size();
}

int PLYElement::Find(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Properties.size(); ++i)
  {
    if (this->Properties[i].Name == name && !this->Properties[i].IsList)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int PLYHeader::Find(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Elements.size(); ++i)
  {
    if (this->Elements[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int PLYTypeSize(int vtkType)
{
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
      return 1;
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
      return 2;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT:
      return 4;
    case VTK_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

const char* PLYTypeName(int vtkType)
{
  for (const TypeName& t : TypeNames)
  {
    if (t.Type == vtkType)
    {
      return t.Name;
    }
  }
  return nullptr;
}

bool ParsePLYHeader(const char* bytes, std::size_t size, PLYHeader& header, std::string& error)
{
  header = PLYHeader();
  std::size_t at = 0;
  std::set<std::string> names; // of the current element's properties
  bool sawFormat = false;
  for (std::size_t lineNumber = 1;; ++lineNumber)
  {
    const void* found = at < size ? std::memchr(bytes + at, '\n', size - at) : nullptr;
    if (!found)
    {
      error =
        lineNumber == 1 ? "it is not a PLY file (no 'ply' line)" : "the header has no end_header";
      return false;
    }
    const std::size_t end = static_cast<const char*>(found) - bytes;
    std::string line(bytes + at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    const std::vector<std::string> w = Words(line);
    if (lineNumber == 1)
    {
      if (line != "ply")
      {
        error = "it is not a PLY file (the first line is not 'ply')";
        return false;
      }
      continue;
    }
    if (w.empty())
    {
      continue;
    }
    const std::string& key = w[0];
    if (key == "end_header")
    {
      break;
    }
    bool good = true;
    if (key == "comment")
    {
      header.Comments.push_back(Rest(line, line.find("comment") + 7));
    }
    else if (key == "obj_info")
    {
      header.ObjInfo.push_back(Rest(line, line.find("obj_info") + 8));
    }
    else if (key == "format")
    {
      good = !sawFormat && ParseFormat(w, header, error);
      if (sawFormat)
      {
        error = "two format lines";
      }
      sawFormat = true;
    }
    else if (key == "element")
    {
      good = ParseElement(w, header, error);
      names.clear();
    }
    else if (key == "property")
    {
      good = ParseProperty(w, header, names, error);
    }
    else
    {
      error = "unknown header line '" + line.substr(0, 40) + "'";
      good = false;
    }
    if (!good)
    {
      error = "header line " + std::to_string(lineNumber) + ": " + error;
      return false;
    }
  }
  if (!sawFormat)
  {
    error = "the header has no format line";
    return false;
  }
  header.DataOffset = at;
  return true;
}

std::string FormatPLYHeader(const PLYHeader& header)
{
  std::string text = "ply\nformat ";
  text += header.Encoding == PLYEncoding::Ascii       ? "ascii"
    : header.Encoding == PLYEncoding::BinaryBigEndian ? "binary_big_endian"
                                                      : "binary_little_endian";
  text += " 1.0\n";
  for (const std::string& c : header.Comments)
  {
    text += "comment " + c + "\n";
  }
  for (const std::string& c : header.ObjInfo)
  {
    text += "obj_info " + c + "\n";
  }
  for (const PLYElement& e : header.Elements)
  {
    text += "element " + e.Name + " " + std::to_string(e.Count) + "\n";
    for (const PLYProperty& p : e.Properties)
    {
      text += "property ";
      if (p.IsList)
      {
        text += std::string("list ") + PLYTypeName(p.CountType) + " ";
      }
      text += std::string(PLYTypeName(p.Type)) + " " + p.Name + "\n";
    }
  }
  return text + "end_header\n";
}
} // namespace detail
} // namespace rbfknn
