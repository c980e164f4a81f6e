// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOPCDHeader.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <limits>
#include <sstream>

namespace rbfknn
{
namespace detail
{

std::size_t PCDHeader::RecordBytes() const
{
  std::size_t bytes = 0;
  for (const auto& field : this->Fields)
  {
    bytes += field.Bytes();
  }
  return bytes;
}

std::size_t PCDHeader::PackedRecordBytes() const
{
  std::size_t bytes = 0;
  for (const auto& field : this->Fields)
  {
    bytes += field.IsPadding() ? 0 : field.Bytes();
  }
  return bytes;
}

std::size_t PCDHeader::AsciiValues() const
{
  std::size_t values = 0;
  for (const auto& field : this->Fields)
  {
    values += static_cast<std::size_t>(field.Count);
  }
  return values;
}

int PCDHeader::Find(const char* name) const
{
  for (std::size_t i = 0; i < this->Fields.size(); ++i)
  {
    if (this->Fields[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

namespace
{
constexpr std::size_t PCDMaximumLine = 1 << 20;

std::vector<std::string> Tokens(const std::string& line)
{
  std::vector<std::string> tokens;
  std::size_t at = 0;
  while (true)
  {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string::npos)
    {
      return tokens;
    }
    const std::size_t end = line.find_first_of(" \t\r", at);
    tokens.push_back(line.substr(at, end == std::string::npos ? std::string::npos : end - at));
    at = end;
  }
}

/// At most 40 characters of `token` for a message, the unprintable ones as '?'.
std::string Shown(const std::string& token)
{
  std::string shown = token.substr(0, 40);
  for (char& c : shown)
  {
    c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return shown;
}

bool ToUnsigned(const std::string& token, std::uint64_t& value)
{
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool ToDouble(const std::string& token, double& value)
{
  const char* begin = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// The state of a header being parsed: which lines were seen.
struct HeaderParser
{
  PCDHeader& Header;
  bool HasWidth = false;
  bool HasHeight = false;
  bool HasPoints = false;

  /// One line's keyword and values; false with `error` on a bad one.
  bool Line(const std::vector<std::string>& t, std::string& error);
  bool PerField(const std::vector<std::string>& t, std::string& error);
  /// The checks that need the whole header.
  bool Finish(std::string& error);
};

bool HeaderParser::PerField(const std::vector<std::string>& t, std::string& error)
{
  const std::string& key = t[0];
  if (this->Header.Fields.empty())
  {
    error = key + " before FIELDS";
    return false;
  }
  if (t.size() - 1 != this->Header.Fields.size())
  {
    error = key + " has " + std::to_string(t.size() - 1) + " entries for " +
      std::to_string(this->Header.Fields.size()) + " fields";
    return false;
  }
  for (std::size_t i = 1; i < t.size(); ++i)
  {
    PCDField& field = this->Header.Fields[i - 1];
    std::uint64_t value = 0;
    if (key == "TYPE")
    {
      field.Type = t[i].size() == 1
        ? static_cast<char>(std::toupper(static_cast<unsigned char>(t[i][0])))
        : '?';
      continue;
    }
    if (!ToUnsigned(t[i], value) || value > static_cast<std::uint64_t>(PCDMaximumCount))
    {
      error = key + " of field " + field.Name + " is not a number up to " +
        std::to_string(PCDMaximumCount) + ": " + t[i];
      return false;
    }
    (key == "SIZE" ? field.Size : field.Count) = static_cast<int>(value);
  }
  return true;
}

bool HeaderParser::Line(const std::vector<std::string>& t, std::string& error)
{
  const std::string& key = t[0];
  if (key == "VERSION")
  {
    this->Header.Version = t.size() > 1 ? t[1] : "";
    return true;
  }
  if (key == "FIELDS" || key == "COLUMNS")
  {
    this->Header.Fields.assign(t.size() - 1, PCDField());
    for (std::size_t i = 1; i < t.size(); ++i)
    {
      this->Header.Fields[i - 1].Name = t[i];
    }
    return true;
  }
  if (key == "SIZE" || key == "TYPE" || key == "COUNT")
  {
    return this->PerField(t, error);
  }
  if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS")
  {
    std::uint64_t& target = key == "WIDTH" ? this->Header.Width
      : key == "HEIGHT"                    ? this->Header.Height
                                           : this->Header.Points;
    (key == "WIDTH" ? this->HasWidth : key == "HEIGHT" ? this->HasHeight : this->HasPoints) = true;
    if (t.size() != 2 || !ToUnsigned(t[1], target))
    {
      error = key + " is not one unsigned integer";
      return false;
    }
    return true;
  }
  if (key == "VIEWPOINT")
  {
    this->Header.HasViewpoint = true;
    bool ok = t.size() == 8;
    for (std::size_t i = 1; ok && i < 8; ++i)
    {
      ok = ToDouble(t[i], this->Header.Viewpoint[i - 1]);
    }
    if (!ok)
    {
      error = "VIEWPOINT is not 7 numbers (tx ty tz qw qx qy qz)";
    }
    return ok;
  }
  error = "unknown header line " + Shown(key);
  return false;
}

bool HeaderParser::Finish(std::string& error)
{
  PCDHeader& h = this->Header;
  if (h.Fields.empty())
  {
    error = "no FIELDS line";
    return false;
  }
  for (const auto& f : h.Fields)
  {
    const bool sized = f.Size == 1 || f.Size == 2 || f.Size == 4 || f.Size == 8;
    const bool typed = f.Type == 'I' || f.Type == 'U' || (f.Type == 'F' && f.Size >= 4);
    if (!sized || !typed || f.Count < 1)
    {
      error = "field " + f.Name + " has an unknown type (SIZE " + std::to_string(f.Size) +
        " TYPE " + std::string(1, f.Type) + " COUNT " + std::to_string(f.Count) + ")";
      return false;
    }
  }
  if (!this->HasPoints && !this->HasWidth)
  {
    error = "no POINTS and no WIDTH line";
    return false;
  }
  if (!this->HasWidth)
  {
    h.Width = h.Points;
    h.Height = 1;
  }
  if (h.Height != 0 && h.Width > std::numeric_limits<std::uint64_t>::max() / h.Height)
  {
    error = "WIDTH x HEIGHT overflows";
    return false;
  }
  if (!this->HasPoints)
  {
    h.Points = h.Width * h.Height;
  }
  if (h.Width * h.Height != h.Points)
  {
    error = "WIDTH " + std::to_string(h.Width) + " x HEIGHT " + std::to_string(h.Height) +
      " is not POINTS " + std::to_string(h.Points);
    return false;
  }
  return true;
}
} // namespace

bool ParsePCDHeader(const char* bytes, std::size_t size, PCDHeader& header, std::string& error)
{
  header = PCDHeader();
  if (size == 0)
  {
    error = "the file is empty";
    return false;
  }
  HeaderParser parser{ header };
  std::size_t at = 0;
  while (at < size)
  {
    const char* newline = static_cast<const char*>(std::memchr(bytes + at, '\n', size - at));
    const std::size_t end = newline ? static_cast<std::size_t>(newline - bytes) : size;
    if (end - at > PCDMaximumLine)
    {
      error = "a header line is longer than " + std::to_string(PCDMaximumLine) + " bytes";
      return false;
    }
    const std::vector<std::string> t = Tokens(std::string(bytes + at, end - at));
    at = newline ? end + 1 : size;
    if (t.empty() || t[0][0] == '#')
    {
      continue;
    }
    if (t[0] == "DATA")
    {
      const std::string encoding = t.size() == 2 ? t[1] : "";
      if (encoding != "ascii" && encoding != "binary" && encoding != "binary_compressed")
      {
        error = "unknown DATA " + Shown(encoding);
        return false;
      }
      header.Encoding = encoding == "ascii" ? PCDEncoding::Ascii
        : encoding == "binary"              ? PCDEncoding::Binary
                                            : PCDEncoding::BinaryCompressed;
      header.DataOffset = at;
      return parser.Finish(error);
    }
    if (!parser.Line(t, error))
    {
      return false;
    }
  }
  error = "no DATA line (is it a PCD file?)";
  return false;
}

namespace
{
std::string Number(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}
} // namespace

std::string FormatPCDHeader(const PCDHeader& header)
{
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7";
  // One line a key, a value a field.
  const auto line = [&](const char* key, auto value)
  {
    out << '\n' << key;
    for (const auto& f : header.Fields)
    {
      out << ' ' << value(f);
    }
  };
  line("FIELDS", [](const PCDField& f) { return f.Name; });
  line("SIZE", [](const PCDField& f) { return f.Size; });
  line("TYPE", [](const PCDField& f) { return f.Type; });
  line("COUNT", [](const PCDField& f) { return f.Count; });
  out << "\nWIDTH " << header.Width << "\nHEIGHT " << header.Height << "\nVIEWPOINT";
  for (double v : header.Viewpoint)
  {
    out << ' ' << Number(v);
  }
  out << "\nPOINTS " << header.Points << "\nDATA "
      << (header.Encoding == PCDEncoding::Binary ? "binary" : "ascii") << "\n";
  return out.str();
}

} // namespace detail
} // namespace rbfknn
