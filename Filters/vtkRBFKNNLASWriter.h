// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNLASWriter
 * @brief   write a point set as an uncompressed LAS 1.2 or 1.4 LiDAR point cloud
 *
 * vtkRBFKNNLASWriter writes the points of any vtkPointSet (its cells are not written) as
 * LAS 1.2 (FileVersion LAS_1_2) or LAS 1.4 (LAS_1_4, the default). The point data record
 * format follows from the point-data arrays: LAS 1.2 writes format 0, 1 with a GpsTime
 * array, 2 with an RGB array, 3 with both; LAS 1.4 writes format 6, 7 with RGB, 8 with NIR
 * (GPS time is part of formats 6-8: 0 without a GpsTime array).
 *
 * The point-data arrays vtkRBFKNNLASReader makes are written where present, by name, of any
 * numeric type: Intensity, ReturnNumber, NumberOfReturns, ScanDirectionFlag,
 * EdgeOfFlightLine, Classification, ClassificationFlags, ScannerChannel, ScanAngle (degrees),
 * UserData, PointSourceId, GpsTime, RGB (3 components; unsigned char values are scaled to 16
 * bits, x 257) and NIR. Values are rounded and clamped to their field (ReturnNumber to 7 in
 * LAS 1.2 and 15 in 1.4, Classification to 31 in 1.2, ScanAngle to +-90 degrees in 1.2 and
 * +-180 in 1.4 in steps of 0.006). Without a ReturnNumber or NumberOfReturns array these are
 * 1; the other missing fields are 0. Other arrays are not written.
 *
 * Coordinates: the offset of each axis is the minimum of the points' bounds on it, and one
 * scale serves the three axes: the smallest power of ten s with E / s <= 1e9, E the largest
 * extent of the bounds (0.001 when E is 0). So s is 0.001 or finer up to E = 1e6 data units
 * (1e-9 for E = 1), every coordinate fits the file's 32-bit integers, and a point read back
 * is within s / 2 (plus the rounding of a double) of the point written. GetWrittenScale()
 * and GetWrittenOffset() give what the last write used.
 *
 * Errors (nothing is left on disk): no FileName, no input, a point with a NaN or infinite
 * coordinate, bounds whose extent is not finite, more than 2^32 - 1 points in LAS 1.2, a
 * file that cannot be written.
 *
 * @sa
 * vtkRBFKNNLASReader
 */
#ifndef vtkRBFKNNLASWriter_h
#define vtkRBFKNNLASWriter_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPointSet;

class RBFKNNFILTERS_EXPORT vtkRBFKNNLASWriter : public vtkWriter
{
public:
  static vtkRBFKNNLASWriter* New();
  vtkTypeMacro(vtkRBFKNNLASWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The LAS file to write. Default none.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  enum FileVersions
  {
    LAS_1_2 = 0,
    LAS_1_4 = 1
  };

  ///@{
  /**
   * The LAS version written: LAS_1_2 (point formats 0-3, read by every LAS reader) or
   * LAS_1_4 (formats 6-8: 15 returns, 256 classes, the scanner channel, a finer scan angle).
   * Default LAS_1_4.
   */
  vtkSetClampMacro(FileVersion, int, LAS_1_2, LAS_1_4);
  vtkGetMacro(FileVersion, int);
  void SetFileVersionToLAS12() { this->SetFileVersion(LAS_1_2); }
  void SetFileVersionToLAS14() { this->SetFileVersion(LAS_1_4); }
  ///@}

  ///@{
  /**
   * What the last successful write used: the point data record format, and the scale and
   * offset of X, Y and Z.
   */
  vtkGetMacro(WrittenPointFormat, int);
  vtkGetVector3Macro(WrittenScale, double);
  vtkGetVector3Macro(WrittenOffset, double);
  ///@}

  /// The input, a vtkPointSet.
  vtkPointSet* GetInput();

protected:
  vtkRBFKNNLASWriter();
  ~vtkRBFKNNLASWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkRBFKNNLASWriter(const vtkRBFKNNLASWriter&) = delete;
  void operator=(const vtkRBFKNNLASWriter&) = delete;

  /// Write `input` to FileName; "" or what is wrong.
  std::string WriteFile(vtkPointSet* input);

  char* FileName = nullptr;
  int FileVersion = LAS_1_4;
  int WrittenPointFormat = 0;
  double WrittenScale[3] = { 0.0, 0.0, 0.0 };
  double WrittenOffset[3] = { 0.0, 0.0, 0.0 };
};

#endif
