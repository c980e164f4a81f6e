// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNLASReader
 * @brief   read an uncompressed LAS 1.0-1.4 LiDAR point cloud into a vtkPolyData
 *
 * vtkRBFKNNLASReader reads the ASPRS LAS format, versions 1.0 to 1.4, point data record
 * formats 0 to 10, uncompressed. Each point's X, Y and Z are the file's 32-bit integers times
 * the header's scale plus its offset, computed and stored in double, so that coordinates far
 * from the origin (UTM, state plane) keep the file's precision. The output has one vertex cell
 * a point and the standard dimensions as point-data arrays:
 * - Intensity (unsigned short), ReturnNumber, NumberOfReturns, ScanDirectionFlag,
 *   EdgeOfFlightLine, Classification, UserData (unsigned char), PointSourceId (unsigned
 *   short);
 * - ClassificationFlags (unsigned char): bit 0 synthetic, 1 key-point, 2 withheld, 3 overlap
 *   (formats 0-5 have the first three, in the classification byte, whose low 5 bits are then
 *   Classification); ScannerChannel (unsigned char, formats 6-10);
 * - ScanAngle (float, degrees): the signed whole-degree rank of formats 0-5, or the signed
 *   16-bit count of 0.006 degrees of formats 6-10 times 0.006;
 * - GpsTime (double, formats 1 and 3-10), RGB (3 x unsigned short, the file's 16-bit values
 *   unchanged: formats 2, 3, 5, 7, 8, 10), NIR (unsigned short, formats 8 and 10).
 * Extra bytes a point (a record longer than its format's) and waveform packets are skipped,
 * with a warning for extra bytes. VLRs and EVLRs (the coordinate system among them) are not
 * read. In LAS 1.4 the 64-bit point count is used (the legacy 32-bit one if that is 0).
 *
 * The header is checked before anything is allocated: the signature, the version, the
 * header size, the offset to the point data, the format and its record length, the scales
 * and offsets, and the point count times the record length against the file's size. A
 * missing, truncated or corrupt file is an error naming the file and the problem, with an
 * empty output and the ErrorCode set; so is a LAZ file (a .laz name or a compressed format),
 * which Debian has no library for: decompress it first (`pdal translate in.laz out.las` or
 * laszip).
 *
 * @sa
 * vtkRBFKNNLASWriter
 */
#ifndef vtkRBFKNNLASReader_h
#define vtkRBFKNNLASReader_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class RBFKNNFILTERS_EXPORT vtkRBFKNNLASReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRBFKNNLASReader* New();
  vtkTypeMacro(vtkRBFKNNLASReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The LAS file to read. Default none.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * What the last read found in the file's header; 0 before a successful read. The
   * version (1 and 0-4), the point data record format (0-10) and its record length in bytes,
   * the number of point records, and the scale and offset of X, Y and Z.
   */
  vtkGetMacro(VersionMajor, int);
  vtkGetMacro(VersionMinor, int);
  vtkGetMacro(PointDataFormat, int);
  vtkGetMacro(PointRecordLength, int);
  vtkGetMacro(NumberOfPointRecords, vtkTypeInt64);
  vtkGetVector3Macro(Scale, double);
  vtkGetVector3Macro(Offset, double);
  ///@}

protected:
  vtkRBFKNNLASReader();
  ~vtkRBFKNNLASReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkRBFKNNLASReader(const vtkRBFKNNLASReader&) = delete;
  void operator=(const vtkRBFKNNLASReader&) = delete;

  /// Read the file into `output`; "" or what is wrong.
  std::string ReadFile(vtkPolyData* output);

  char* FileName = nullptr;
  int VersionMajor = 0;
  int VersionMinor = 0;
  int PointDataFormat = 0;
  int PointRecordLength = 0;
  vtkTypeInt64 NumberOfPointRecords = 0;
  double Scale[3] = { 0.0, 0.0, 0.0 };
  double Offset[3] = { 0.0, 0.0, 0.0 };
};

#endif
