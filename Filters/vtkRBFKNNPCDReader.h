// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNPCDReader
 * @brief   read a PCD file (PCL's Point Cloud Data format) into a point cloud
 *
 * vtkRBFKNNPCDReader reads PCD files of versions 0.5 to 0.7 with DATA ascii, binary or
 * binary_compressed (LZF), with any FIELDS, SIZE, TYPE and COUNT. Output: a
 * vtkPolyData with one vertex cell per point, so that it renders as a cloud:
 * - the points from x y z, float or double as the file stores them;
 * - normal_x normal_y normal_z as the 3-component `Normals`, the active normals;
 * - rgb or rgba (packed in 4 bytes, as PCL stores them) as the unsigned char arrays
 *   `RGB` (3 components) or `RGBA` (4), the active scalars;
 * - curvature as `Curvature`; every other field as an array of its name and type
 *   with COUNT components; PCL's padding fields `_` are skipped;
 * - when the header has a VIEWPOINT, field data `Viewpoint` (7 doubles: tx ty tz qw
 *   qx qy qz) and `ScannerPosition` (tx ty tz), the scanner position that
 *   vtkRBFKNNSmoothFilter's VIEWPOINT normal orientation can face.
 * An organized cloud (HEIGHT > 1) gives all its WIDTH x HEIGHT points, in row order,
 * NaN points included as they are (the filters of this module skip them).
 *
 * The header's counts are checked against the file's size before anything is
 * allocated: a missing, empty, truncated or corrupt file, an unknown TYPE or a file
 * without x y z is an error naming the file and the problem, with an empty output.
 * Documentation/Formats.md has the details.
 *
 * @sa
 * vtkRBFKNNPCDWriter vtkRBFKNNSmoothFilter
 */
#ifndef vtkRBFKNNPCDReader_h
#define vtkRBFKNNPCDReader_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class RBFKNNFILTERS_EXPORT vtkRBFKNNPCDReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRBFKNNPCDReader* New();
  vtkTypeMacro(vtkRBFKNNPCDReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PCD file to read. Default empty (an error when the reader runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /**
   * 1 if `fileName` opens and starts with a PCD header (a VERSION, FIELDS or comment
   * line), else 0. Cheap: it reads the first line only.
   */
  int CanReadFile(const char* fileName);

protected:
  vtkRBFKNNPCDReader();
  ~vtkRBFKNNPCDReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkRBFKNNPCDReader(const vtkRBFKNNPCDReader&) = delete;
  void operator=(const vtkRBFKNNPCDReader&) = delete;

  std::string FileName;
};

#endif
