// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNPLYWriter
 * @brief   write a point set as a PLY file, every point-data array kept
 *
 * vtkRBFKNNPLYWriter writes any vtkPointSet as PLY 1.0, binary_little_endian (the
 * default) or ascii (DataMode), one element `vertex`, that vtkRBFKNNPLYReader reads
 * back bit for bit (names, types, values) and other PLY readers read too:
 * - the points as x y z, float if the points are float, else double;
 * - the active normals (or `Normals`; 3 float or double components) as nx ny nz;
 * - the active scalars if they are unsigned char of 3 or 4 components (else `RGB` or
 *   `RGBA`) as uchar red green blue [alpha];
 * - every other numeric point-data array as properties of its type (blanks in its name
 *   replaced by `_`, a suffix where a name is taken): a 1-component array as NAME, a
 *   multi-component one as NAME_0, NAME_1 ...; PLY has no 64-bit integers, so such
 *   arrays are written as double, and arrays that are not numeric are left out, with
 *   a warning;
 * - the field data string arrays `Comments` and `ObjInfo` as comment and obj_info lines.
 * Cells are not written: the file is a point cloud. Floating-point values in ASCII are
 * written in the shortest form that reads back to the same bits. A file that cannot be
 * opened or written is an error.
 *
 * @sa
 * vtkRBFKNNPLYReader vtkRBFKNNPCDWriter
 */
#ifndef vtkRBFKNNPLYWriter_h
#define vtkRBFKNNPLYWriter_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPointSet;

class RBFKNNFILTERS_EXPORT vtkRBFKNNPLYWriter : public vtkWriter
{
public:
  static vtkRBFKNNPLYWriter* New();
  vtkTypeMacro(vtkRBFKNNPLYWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PLY file to write. Default empty (an error when the writer runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  enum DataModes
  {
    ASCII = 0,  ///< format ascii: text, one line a point
    BINARY = 1, ///< format binary_little_endian: smaller and faster
  };

  ///@{
  /**
   * format ascii (ASCII, 0) or binary_little_endian (BINARY, 1, the default).
   */
  vtkSetClampMacro(DataMode, int, ASCII, BINARY);
  vtkGetMacro(DataMode, int);
  void SetDataModeToAscii() { this->SetDataMode(ASCII); }
  void SetDataModeToBinary() { this->SetDataMode(BINARY); }
  ///@}

  /// The input, a vtkPointSet (nullptr before one is connected).
  vtkPointSet* GetInput();

protected:
  vtkRBFKNNPLYWriter();
  ~vtkRBFKNNPLYWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkRBFKNNPLYWriter(const vtkRBFKNNPLYWriter&) = delete;
  void operator=(const vtkRBFKNNPLYWriter&) = delete;

  std::string FileName;
  int DataMode = BINARY;
};

#endif
