// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOLAS.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <sstream>

namespace rbfknn
{
namespace detail
{
namespace
{
// Little-endian fields, assembled byte by byte: the same on any host.
uint64_t LoadUnsigned(const unsigned char* p, int bytes)
{
  uint64_t value = 0;
  for (int b = bytes - 1; b >= 0; --b)
  {
    value = (value << 8) | p[b];
  }
  return value;
}
uint16_t U16(const unsigned char* p)
{
  return static_cast<uint16_t>(LoadUnsigned(p, 2));
}
uint32_t U32(const unsigned char* p)
{
  return static_cast<uint32_t>(LoadUnsigned(p, 4));
}
uint64_t U64(const unsigned char* p)
{
  return LoadUnsigned(p, 8);
}
double F64(const unsigned char* p)
{
  const uint64_t bits = U64(p);
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

void StoreUnsigned(unsigned char* p, uint64_t value, int bytes)
{
  for (int b = 0; b < bytes; ++b)
  {
    p[b] = static_cast<unsigned char>(value & 0xFF);
    value >>= 8;
  }
}
void StoreF64(unsigned char* p, double value)
{
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  StoreUnsigned(p, bits, 8);
}

/// `value` rounded and clamped to [lo, hi]; NaN gives lo.
double RoundClamp(double value, double lo, double hi)
{
  return value >= lo ? std::min(std::round(value), hi) : lo;
}

/// The smallest header size of LAS 1.`minor`.
int MinimumHeaderSize(int minor)
{
  return minor >= 4 ? LASHeaderSize14 : minor == 3 ? 235 : LASHeaderSize12;
}

/// The scale and offset of axis `c`: scale non-zero, LASQuantizationIsFinite().
std::string CheckQuantization(const LASHeader& h, int c)
{
  const double s = h.Scale[c], o = h.Offset[c];
  std::ostringstream problem;
  if (s == 0.0)
  {
    problem << "the "
            << "XYZ"[c] << " scale is 0";
  }
  else if (!LASQuantizationIsFinite(s, o))
  {
    problem << "the "
            << "XYZ"[c] << " scale " << s << " and offset " << o
            << " do not give finite coordinates";
  }
  return problem.str();
}

/// The point count, from the 64-bit count of LAS 1.4 or the legacy 32-bit one.
void DecodePointCount(const unsigned char* b, LASHeader& h, std::ostringstream& warnings)
{
  const uint32_t legacy = U32(b + 107);
  h.PointCount = legacy;
  for (int r = 0; r < 5; ++r)
  {
    h.PointsByReturn[r] = U32(b + 111 + 4 * r);
  }
  if (h.VersionMinor < 4)
  {
    return;
  }
  const uint64_t extended = U64(b + 247);
  if (extended == 0 && legacy != 0)
  {
    warnings << "the LAS 1.4 point count is 0 but the legacy count is " << legacy
             << ": the legacy count is used. ";
    return;
  }
  if (legacy != 0 && legacy != extended)
  {
    warnings << "the legacy point count " << legacy << " differs from the LAS 1.4 count "
             << extended << ": the LAS 1.4 count is used. ";
  }
  h.PointCount = extended;
  for (int r = 0; r < 15; ++r)
  {
    h.PointsByReturn[r] = U64(b + 255 + 8 * r);
  }
}
} // namespace

bool LASQuantizationIsFinite(double scale, double offset)
{
  return std::isfinite(scale) && std::isfinite(offset) &&
    std::isfinite(std::abs(scale) * 4294967296.0 + std::abs(offset));
}

bool GetLASRecordLayout(int format, LASRecordLayout& layout)
{
  static const int lengths[11] = { 20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67 };
  if (format < 0 || format > 10)
  {
    return false;
  }
  layout = LASRecordLayout();
  layout.Format = format;
  layout.Extended = format >= 6;
  layout.MinimumLength = lengths[format];
  // The GPS time follows the core fields (20 or 22 bytes); the colour follows it (or the core
  // of format 2); NIR follows the colour. Waveform packets (4, 5, 9, 10) are not read.
  const int core = layout.Extended ? 22 : 20;
  const bool hasTime = format != 0 && format != 2;
  const bool hasColor =
    format == 2 || format == 3 || format == 5 || format == 7 || format == 8 || format == 10;
  layout.GpsTime = hasTime ? core : -1;
  layout.RGB = hasColor ? core + (hasTime ? 8 : 0) : -1;
  layout.NIR = (format == 8 || format == 10) ? layout.RGB + 6 : -1;
  return true;
}

std::string DecodeLASHeader(
  const unsigned char* b, size_t size, uint64_t fileSize, LASHeader& h, std::string& warningText)
{
  std::ostringstream problem, warnings;
  if (fileSize < LASHeaderSize12 || size < LASHeaderSize12)
  {
    problem << "the file has " << fileSize << " bytes, fewer than the " << LASHeaderSize12
            << " of a LAS header";
    return problem.str();
  }
  if (std::memcmp(b, "LASF", 4) != 0)
  {
    return "it does not start with the LAS signature \"LASF\": not a LAS file";
  }
  h.VersionMajor = b[24];
  h.VersionMinor = b[25];
  if (h.VersionMajor != 1 || h.VersionMinor > 4)
  {
    problem << "LAS version " << h.VersionMajor << "." << h.VersionMinor
            << " is not one of 1.0-1.4";
    return problem.str();
  }
  h.GlobalEncoding = U16(b + 6);
  h.HeaderSize = U16(b + 94);
  h.OffsetToPointData = U32(b + 96);
  h.NumberOfVLRs = U32(b + 100);
  const int minimumHeader = MinimumHeaderSize(h.VersionMinor);
  if (h.HeaderSize < minimumHeader || h.HeaderSize > fileSize)
  {
    problem << "the header size " << h.HeaderSize << " is not between the " << minimumHeader
            << " bytes of a LAS 1." << h.VersionMinor << " header and the file's " << fileSize
            << " bytes";
    return problem.str();
  }
  if (size < static_cast<size_t>(minimumHeader))
  {
    return "the header could not be read whole";
  }
  if (h.OffsetToPointData < h.HeaderSize || h.OffsetToPointData > fileSize)
  {
    problem << "the offset to the point data " << h.OffsetToPointData << " is not between the "
            << "header size " << h.HeaderSize << " and the file size " << fileSize;
    return problem.str();
  }
  const int formatByte = b[104];
  if (formatByte & 0xC0)
  {
    return "its point format byte " + std::to_string(formatByte) +
      " has the compression bit set: " + LAZMessage();
  }
  h.Format = formatByte;
  LASRecordLayout layout;
  if (!GetLASRecordLayout(h.Format, layout))
  {
    problem << "the point data record format " << h.Format << " is not one of 0-10";
    return problem.str();
  }
  h.RecordLength = U16(b + 105);
  if (h.RecordLength < layout.MinimumLength)
  {
    problem << "the point record length " << h.RecordLength << " is below the "
            << layout.MinimumLength << " bytes of point format " << h.Format;
    return problem.str();
  }
  for (int c = 0; c < 3; ++c)
  {
    h.Scale[c] = F64(b + 131 + 8 * c);
    h.Offset[c] = F64(b + 155 + 8 * c);
    h.Max[c] = F64(b + 179 + 16 * c);
    h.Min[c] = F64(b + 187 + 16 * c);
    const std::string bad = CheckQuantization(h, c);
    if (!bad.empty())
    {
      return bad;
    }
  }
  DecodePointCount(b, h, warnings);
  const uint64_t available = fileSize - h.OffsetToPointData;
  if (h.PointCount > available / h.RecordLength)
  {
    problem << "the header counts " << h.PointCount << " points of " << h.RecordLength
            << " bytes, but only " << available << " bytes follow the offset to the point data "
            << h.OffsetToPointData << " (room for " << available / h.RecordLength
            << "): the file is truncated or its header corrupt";
    return problem.str();
  }
  if (h.RecordLength > layout.MinimumLength)
  {
    warnings << "the " << h.RecordLength - layout.MinimumLength
             << " extra bytes of each point record (beyond the " << layout.MinimumLength
             << " of point format " << h.Format << ") are ignored. ";
  }
  warningText = warnings.str();
  return std::string();
}

std::vector<unsigned char> EncodeLASHeader(const LASHeader& h)
{
  const bool v14 = h.VersionMinor >= 4;
  std::vector<unsigned char> bytes(v14 ? LASHeaderSize14 : LASHeaderSize12, 0);
  unsigned char* b = bytes.data();
  std::memcpy(b, "LASF", 4);
  StoreUnsigned(b + 6, h.GlobalEncoding, 2);
  b[24] = 1;
  b[25] = static_cast<unsigned char>(h.VersionMinor);
  std::memcpy(b + 26, "OTHER", 5);
  std::memcpy(b + 58, "RBFKNN vtkRBFKNNLASWriter", 25);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (gmtime_r(&now, &utc))
  {
    StoreUnsigned(b + 90, static_cast<uint64_t>(utc.tm_yday + 1), 2);
    StoreUnsigned(b + 92, static_cast<uint64_t>(utc.tm_year + 1900), 2);
  }
  StoreUnsigned(b + 94, bytes.size(), 2);
  StoreUnsigned(b + 96, h.OffsetToPointData, 4);
  StoreUnsigned(b + 100, h.NumberOfVLRs, 4);
  b[104] = static_cast<unsigned char>(h.Format);
  StoreUnsigned(b + 105, h.RecordLength, 2);
  // The legacy counts: 0 for formats 6-10 (LAS 1.4), else the 32-bit ones.
  if (h.Format < 6 && h.PointCount <= UINT32_MAX)
  {
    StoreUnsigned(b + 107, h.PointCount, 4);
    for (int r = 0; r < 5; ++r)
    {
      StoreUnsigned(b + 111 + 4 * r, h.PointsByReturn[r], 4);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    StoreF64(b + 131 + 8 * c, h.Scale[c]);
    StoreF64(b + 155 + 8 * c, h.Offset[c]);
    StoreF64(b + 179 + 16 * c, h.Max[c]);
    StoreF64(b + 187 + 16 * c, h.Min[c]);
  }
  if (v14)
  {
    // 227: start of waveform data, 235: first EVLR, 243: number of EVLRs, all 0.
    StoreUnsigned(b + 247, h.PointCount, 8);
    for (int r = 0; r < 15; ++r)
    {
      StoreUnsigned(b + 255 + 8 * r, h.PointsByReturn[r], 8);
    }
  }
  return bytes;
}

void DecodeLASPoint(const unsigned char* r, const LASRecordLayout& layout, LASPoint& p)
{
  for (int c = 0; c < 3; ++c)
  {
    p.XYZ[c] = static_cast<int32_t>(U32(r + 4 * c));
  }
  p.Intensity = U16(r + 12);
  if (layout.Extended)
  {
    p.ReturnNumber = r[14] & 15;
    p.NumberOfReturns = r[14] >> 4;
    p.ClassificationFlags = r[15] & 15;
    p.ScannerChannel = (r[15] >> 4) & 3;
    p.ScanDirectionFlag = (r[15] >> 6) & 1;
    p.EdgeOfFlightLine = r[15] >> 7;
    p.Classification = r[16];
    p.UserData = r[17];
    // A signed 16-bit count of 0.006 degrees.
    p.ScanAngle = static_cast<float>(static_cast<int16_t>(U16(r + 18)) * 0.006);
    p.PointSourceId = U16(r + 20);
  }
  else
  {
    p.ReturnNumber = r[14] & 7;
    p.NumberOfReturns = (r[14] >> 3) & 7;
    p.ScanDirectionFlag = (r[14] >> 6) & 1;
    p.EdgeOfFlightLine = r[14] >> 7;
    // Bits 0-4 the class, 5-7 synthetic, key-point, withheld.
    p.Classification = r[15] & 31;
    p.ClassificationFlags = r[15] >> 5;
    p.ScannerChannel = 0;
    // The rank: a signed byte of whole degrees.
    p.ScanAngle = static_cast<float>(static_cast<int8_t>(r[16]));
    p.UserData = r[17];
    p.PointSourceId = U16(r + 18);
  }
  p.GpsTime = layout.GpsTime >= 0 ? F64(r + layout.GpsTime) : 0.0;
  for (int c = 0; c < 3; ++c)
  {
    p.RGB[c] = layout.RGB >= 0 ? U16(r + layout.RGB + 2 * c) : 0;
  }
  p.NIR = layout.NIR >= 0 ? U16(r + layout.NIR) : 0;
}

void EncodeLASPoint(const LASPoint& p, const LASRecordLayout& layout, unsigned char* r)
{
  std::memset(r, 0, layout.MinimumLength);
  for (int c = 0; c < 3; ++c)
  {
    StoreUnsigned(r + 4 * c, static_cast<uint32_t>(p.XYZ[c]), 4);
  }
  StoreUnsigned(r + 12, p.Intensity, 2);
  const int edge = std::min<int>(p.EdgeOfFlightLine, 1) << 7;
  const int direction = std::min<int>(p.ScanDirectionFlag, 1) << 6;
  if (layout.Extended)
  {
    r[14] = static_cast<unsigned char>(
      std::min<int>(p.ReturnNumber, 15) | std::min<int>(p.NumberOfReturns, 15) << 4);
    r[15] = static_cast<unsigned char>(
      (p.ClassificationFlags & 15) | std::min<int>(p.ScannerChannel, 3) << 4 | direction | edge);
    r[16] = p.Classification;
    r[17] = p.UserData;
    const double steps = RoundClamp(p.ScanAngle / 0.006, -30000, 30000);
    StoreUnsigned(r + 18, static_cast<uint16_t>(static_cast<int16_t>(steps)), 2);
    StoreUnsigned(r + 20, p.PointSourceId, 2);
  }
  else
  {
    r[14] = static_cast<unsigned char>(std::min<int>(p.ReturnNumber, 7) |
      std::min<int>(p.NumberOfReturns, 7) << 3 | direction | edge);
    r[15] = static_cast<unsigned char>(
      std::min<int>(p.Classification, 31) | (p.ClassificationFlags & 7) << 5);
    r[16] = static_cast<unsigned char>(static_cast<int8_t>(RoundClamp(p.ScanAngle, -90, 90)));
    r[17] = p.UserData;
    StoreUnsigned(r + 18, p.PointSourceId, 2);
  }
  if (layout.GpsTime >= 0)
  {
    StoreF64(r + layout.GpsTime, p.GpsTime);
  }
  for (int c = 0; layout.RGB >= 0 && c < 3; ++c)
  {
    StoreUnsigned(r + layout.RGB + 2 * c, p.RGB[c], 2);
  }
  if (layout.NIR >= 0)
  {
    StoreUnsigned(r + layout.NIR, p.NIR, 2);
  }
}

const char* const LASPointArrays::Names[LASPointArrays::NUMBER_OF_DIMENSIONS] = { "Intensity",
  "ReturnNumber", "NumberOfReturns", "ScanDirectionFlag", "EdgeOfFlightLine", "Classification",
  "ClassificationFlags", "ScannerChannel", "ScanAngle", "UserData", "PointSourceId", "GpsTime",
  "RGB", "NIR" };

const LASPointArrays::ByteField LASPointArrays::ByteFields[8] = {
  { RETURN_NUMBER, &LASPoint::ReturnNumber }, { NUMBER_OF_RETURNS, &LASPoint::NumberOfReturns },
  { SCAN_DIRECTION, &LASPoint::ScanDirectionFlag }, { EDGE, &LASPoint::EdgeOfFlightLine },
  { CLASSIFICATION, &LASPoint::Classification }, { FLAGS, &LASPoint::ClassificationFlags },
  { CHANNEL, &LASPoint::ScannerChannel }, { USER_DATA, &LASPoint::UserData }
};

void LASPointArrays::Allocate(const LASRecordLayout& layout, vtkIdType n)
{
  auto make = [this, n](Dimension d, vtkDataArray* array, int components)
  {
    array->SetName(Names[d]);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(n);
    this->Out[d].TakeReference(array);
  };
  make(INTENSITY, this->Intensity = vtkUnsignedShortArray::New(), 1);
  for (const ByteField& field : ByteFields)
  {
    if (field.D != CHANNEL || layout.Extended)
    {
      make(field.D, this->Bytes[field.D] = vtkUnsignedCharArray::New(), 1);
    }
  }
  make(SCAN_ANGLE, this->ScanAngle = vtkFloatArray::New(), 1);
  make(SOURCE, this->Source = vtkUnsignedShortArray::New(), 1);
  if (layout.GpsTime >= 0)
  {
    make(GPS, this->GpsTime = vtkDoubleArray::New(), 1);
  }
  if (layout.RGB >= 0)
  {
    make(COLOR, this->Color = vtkUnsignedShortArray::New(), 3);
  }
  if (layout.NIR >= 0)
  {
    make(INFRARED, this->Infrared = vtkUnsignedShortArray::New(), 1);
  }
}

void LASPointArrays::Store(vtkIdType i, const LASPoint& p)
{
  this->Intensity->SetValue(i, p.Intensity);
  for (const ByteField& field : ByteFields)
  {
    if (this->Bytes[field.D])
    {
      this->Bytes[field.D]->SetValue(i, p.*field.Field);
    }
  }
  this->ScanAngle->SetValue(i, p.ScanAngle);
  this->Source->SetValue(i, p.PointSourceId);
  if (this->GpsTime)
  {
    this->GpsTime->SetValue(i, p.GpsTime);
  }
  if (this->Color)
  {
    this->Color->SetTypedTuple(i, p.RGB);
  }
  if (this->Infrared)
  {
    this->Infrared->SetValue(i, p.NIR);
  }
}

void LASPointArrays::AddTo(vtkPointData* pointData) const
{
  for (const auto& array : this->Out)
  {
    if (array)
    {
      pointData->AddArray(array);
    }
  }
}

void LASPointArrays::Find(vtkPointData* pointData)
{
  for (int d = 0; d < NUMBER_OF_DIMENSIONS; ++d)
  {
    vtkDataArray* array = pointData ? pointData->GetArray(Names[d]) : nullptr;
    const int components = d == COLOR ? 3 : 1;
    this->In[d] = array && array->GetNumberOfComponents() == components ? array : nullptr;
  }
}

void LASPointArrays::Load(vtkIdType i, LASPoint& p) const
{
  auto value = [this, i](Dimension d, double hi)
  { return RoundClamp(this->In[d]->GetComponent(i, 0), 0.0, hi); };
  if (this->In[INTENSITY])
  {
    p.Intensity = static_cast<uint16_t>(value(INTENSITY, 65535));
  }
  for (const ByteField& field : ByteFields)
  {
    if (this->In[field.D])
    {
      p.*field.Field = static_cast<uint8_t>(value(field.D, 255));
    }
  }
  if (this->In[SCAN_ANGLE])
  {
    const double angle = this->In[SCAN_ANGLE]->GetComponent(i, 0);
    p.ScanAngle =
      static_cast<float>(std::isnan(angle) ? 0.0 : std::max(-180.0, std::min(angle, 180.0)));
  }
  if (this->In[SOURCE])
  {
    p.PointSourceId = static_cast<uint16_t>(value(SOURCE, 65535));
  }
  if (this->In[GPS])
  {
    p.GpsTime = this->In[GPS]->GetComponent(i, 0);
  }
  if (this->In[COLOR])
  {
    // 8-bit colour (PLY, the decimation's) spans the 16 bits LAS colours use.
    const double factor = this->In[COLOR]->GetDataType() == VTK_UNSIGNED_CHAR ? 257.0 : 1.0;
    for (int c = 0; c < 3; ++c)
    {
      p.RGB[c] = static_cast<uint16_t>(
        RoundClamp(factor * this->In[COLOR]->GetComponent(i, c), 0.0, 65535.0));
    }
  }
  if (this->In[INFRARED])
  {
    p.NIR = static_cast<uint16_t>(value(INFRARED, 65535));
  }
}

std::string LAZMessage()
{
  return "LAZ (compressed LAS) cannot be read: Debian has no LAZ library for this reader. "
         "Decompress the file first, with laszip (laszip -i in.laz -o out.las) or PDAL "
         "(pdal translate in.laz out.las), and open the .las file";
}

} // namespace detail
} // namespace rbfknn
