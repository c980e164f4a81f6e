// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNPCDWriter
 * @brief   write a point set as a PCD file (PCL's Point Cloud Data format)
 *
 * vtkRBFKNNPCDWriter writes any vtkPointSet as PCD v0.7, DATA binary or ascii
 * (DataMode), that PCL and vtkRBFKNNPCDReader read back:
 * - the points as x y z, F 4 if the points are float, else F 8;
 * - `Normals` (or the active normals; 3 float or double components) as normal_x
 *   normal_y normal_z;
 * - unsigned char `RGB` and `RGBA` packed as PCL does: rgb a float's 4 bytes (an
 *   unsigned integer in ASCII, as PCL writes it) with alpha 255, rgba an unsigned
 *   integer;
 * - `Curvature` (one component) as curvature;
 * - every other numeric point-data array as a field of its name (blanks replaced by
 *   `_`, a suffix where a name is taken), its type and COUNT its components;
 *   arrays that are not numeric are left out with a warning;
 * - VIEWPOINT from the field data `Viewpoint` (7 values tx ty tz qw qx qy qz) or, else,
 *   `ScannerPosition` (3 values); 0 0 0 1 0 0 0 without either.
 * The cloud is written unorganized (WIDTH the number of points, HEIGHT 1); cells are
 * not written. Floating-point values in ASCII are written in the shortest form that
 * reads back to the same bits. A file that cannot be opened or written is an error.
 *
 * @sa
 * vtkRBFKNNPCDReader
 */
#ifndef vtkRBFKNNPCDWriter_h
#define vtkRBFKNNPCDWriter_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPointSet;

class RBFKNNFILTERS_EXPORT vtkRBFKNNPCDWriter : public vtkWriter
{
public:
  static vtkRBFKNNPCDWriter* New();
  vtkTypeMacro(vtkRBFKNNPCDWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PCD file to write. Default empty (an error when the writer runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  enum DataModes
  {
    ASCII = 0,  ///< DATA ascii: text, one line a point
    BINARY = 1, ///< DATA binary: little-endian records, smaller and faster
  };

  ///@{
  /**
   * DATA ascii (ASCII, 0) or binary (BINARY, 1, the default).
   */
  vtkSetClampMacro(DataMode, int, ASCII, BINARY);
  vtkGetMacro(DataMode, int);
  void SetDataModeToAscii() { this->SetDataMode(ASCII); }
  void SetDataModeToBinary() { this->SetDataMode(BINARY); }
  ///@}

  /// The input, a vtkPointSet (nullptr before one is connected).
  vtkPointSet* GetInput();

protected:
  vtkRBFKNNPCDWriter();
  ~vtkRBFKNNPCDWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkRBFKNNPCDWriter(const vtkRBFKNNPCDWriter&) = delete;
  void operator=(const vtkRBFKNNPCDWriter&) = delete;

  std::string FileName;
  int DataMode = BINARY;
};

#endif
