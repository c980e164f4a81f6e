// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOLAS.h
 * @brief What the LAS reader and writer share: the public header block (decoded and checked
 * before anything is allocated, and encoded), where each point data record format 0-10 keeps
 * its fields, a point record decoded and encoded, and the named point-data arrays of the
 * standard dimensions (ASPRS LAS 1.4 R15, tables 3-17).
 */
#ifndef rbfknnIOLAS_h
#define rbfknnIOLAS_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDoubleArray;
class vtkFloatArray;
class vtkPointData;
class vtkUnsignedCharArray;
class vtkUnsignedShortArray;

namespace rbfknn
{
namespace detail
{

/// The size of the public header block of LAS 1.0-1.2 and of LAS 1.4.
constexpr int LASHeaderSize12 = 227;
constexpr int LASHeaderSize14 = 375;

/// Where a point data record format keeps its optional fields (byte offsets, -1 when absent).
struct LASRecordLayout
{
  int Format = 0;
  bool Extended = false; ///< formats 6-10: 4-bit returns, 16-bit scan angle, scanner channel
  int MinimumLength = 20;
  int GpsTime = -1;
  int RGB = -1;
  int NIR = -1;
};

/// The layout of point data record format `format`; false unless it is 0-10.
bool GetLASRecordLayout(int format, LASRecordLayout& layout);

/// True when `scale` and `offset` are finite and so is every coordinate they make of 32-bit
/// integers, and every difference of two such coordinates.
bool LASQuantizationIsFinite(double scale, double offset);

/// The fields of the public header block the reader and writer use.
struct LASHeader
{
  int VersionMajor = 1;
  int VersionMinor = 2;
  uint16_t GlobalEncoding = 0;
  uint16_t HeaderSize = LASHeaderSize12;
  uint32_t OffsetToPointData = LASHeaderSize12;
  uint32_t NumberOfVLRs = 0;
  int Format = 0; ///< the point data record format, compression bits removed
  uint16_t RecordLength = 20;
  uint64_t PointCount = 0; ///< the 1.4 64-bit count when there is one, else the legacy count
  uint64_t PointsByReturn[15] = {};
  double Scale[3] = { 0.01, 0.01, 0.01 };
  double Offset[3] = { 0.0, 0.0, 0.0 };
  double Min[3] = { 0.0, 0.0, 0.0 };
  double Max[3] = { 0.0, 0.0, 0.0 };
};

/**
 * Decode the public header block from the file's first `size` bytes (at most 375 needed) and
 * check it against the file's size, before anything is allocated: the signature, the
 * version (1.0-1.4), the header size (at least that of its version), the offset to the
 * point data (within the file, after the header), the format (0-10; a compressed format, LAZ,
 * is refused), the record length (at least the format's), finite non-zero scales and
 * offsets that keep every coordinate finite, and the point count times the record length
 * within what follows the offset. Returns "" or what is wrong; `warnings` gets what is odd
 * but readable (differing legacy and 64-bit counts, extra bytes a point).
 */
std::string DecodeLASHeader(const unsigned char* bytes, size_t size, uint64_t fileSize,
  LASHeader& header, std::string& warnings);

/// The public header block of `header` (227 bytes for LAS 1.2, 375 for 1.4).
std::vector<unsigned char> EncodeLASHeader(const LASHeader& header);

/// One point record, its coordinates as the file's integers.
struct LASPoint
{
  int32_t XYZ[3] = { 0, 0, 0 };
  uint16_t Intensity = 0;
  uint8_t ReturnNumber = 1;
  uint8_t NumberOfReturns = 1;
  uint8_t ScanDirectionFlag = 0;
  uint8_t EdgeOfFlightLine = 0;
  uint8_t Classification = 0;
  uint8_t ClassificationFlags = 0; ///< bit 0 synthetic, 1 key-point, 2 withheld, 3 overlap
  uint8_t ScannerChannel = 0;
  float ScanAngle = 0.0f; ///< degrees
  uint8_t UserData = 0;
  uint16_t PointSourceId = 0;
  double GpsTime = 0.0;
  uint16_t RGB[3] = { 0, 0, 0 };
  uint16_t NIR = 0;
};

/// Decode a record of `layout` (at least layout.MinimumLength bytes).
void DecodeLASPoint(const unsigned char* record, const LASRecordLayout& layout, LASPoint& point);

/// Encode `point` into a record of `layout` (layout.MinimumLength bytes); values beyond a
/// field's width are clamped to it.
void EncodeLASPoint(const LASPoint& point, const LASRecordLayout& layout, unsigned char* record);

/**
 * The point-data arrays of the standard dimensions, named as the LAS specification names
 * them: Intensity, ReturnNumber, NumberOfReturns, ScanDirectionFlag, EdgeOfFlightLine,
 * Classification, ClassificationFlags, ScanAngle (float, degrees), UserData, PointSourceId,
 * ScannerChannel (formats 6-10), GpsTime (double), RGB (3 x uint16), NIR (uint16).
 */
class LASPointArrays
{
public:
  /// The arrays of `layout` with `n` tuples, for a reader.
  void Allocate(const LASRecordLayout& layout, vtkIdType n);
  /// Store `point` as tuple `i` of the allocated arrays.
  void Store(vtkIdType i, const LASPoint& point);
  /// Add the allocated arrays to `pointData`.
  void AddTo(vtkPointData* pointData) const;

  /// For a writer: the arrays of `pointData` with the standard names (any numeric type; RGB
  /// with 3 components). True where found.
  void Find(vtkPointData* pointData);
  bool HasGpsTime() const { return this->In[GPS] != nullptr; }
  bool HasRGB() const { return this->In[COLOR] != nullptr; }
  bool HasNIR() const { return this->In[INFRARED] != nullptr; }
  /// The dimensions of tuple `i` of the arrays found into `point` (the others left as they
  /// are); unsigned char RGB is scaled to 16 bits (x 257), the rest rounded and clamped.
  void Load(vtkIdType i, LASPoint& point) const;

private:
  enum Dimension
  {
    INTENSITY,
    RETURN_NUMBER,
    NUMBER_OF_RETURNS,
    SCAN_DIRECTION,
    EDGE,
    CLASSIFICATION,
    FLAGS,
    CHANNEL,
    SCAN_ANGLE,
    USER_DATA,
    SOURCE,
    GPS,
    COLOR,
    INFRARED,
    NUMBER_OF_DIMENSIONS
  };
  static const char* const Names[NUMBER_OF_DIMENSIONS];
  /// The byte-sized dimensions and their fields.
  struct ByteField
  {
    Dimension D;
    uint8_t LASPoint::*Field;
  };
  static const ByteField ByteFields[8];
  vtkSmartPointer<vtkDataArray> Out[NUMBER_OF_DIMENSIONS];
  vtkUnsignedShortArray* Intensity = nullptr;
  vtkUnsignedCharArray* Bytes[NUMBER_OF_DIMENSIONS] = {}; ///< the uint8 dimensions
  vtkFloatArray* ScanAngle = nullptr;
  vtkUnsignedShortArray* Source = nullptr;
  vtkDoubleArray* GpsTime = nullptr;
  vtkUnsignedShortArray* Color = nullptr;
  vtkUnsignedShortArray* Infrared = nullptr;
  vtkDataArray* In[NUMBER_OF_DIMENSIONS] = {};
};

/// The message for a LAZ (compressed LAS) file: no LAZ library, decompress it first.
std::string LAZMessage();

} // namespace detail
} // namespace rbfknn

#endif
