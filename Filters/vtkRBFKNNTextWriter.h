// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNTextWriter
 * @brief   write a point set as a text point cloud (CSV or XYZ)
 *
 * vtkRBFKNNTextWriter writes any vtkPointSet as a header line and one line a point,
 * the values separated by commas or spaces (Separator; by default commas for a .csv
 * file name, spaces otherwise), that vtkRBFKNNTextReader, PDAL's text reader and
 * CloudCompare read back:
 * - the points as x y z;
 * - `Normals` (or the active normals; 3 float or double components) as nx ny nz;
 * - unsigned char `RGB` and `RGBA` (or 3 or 4 component unsigned char active scalars)
 *   as r g b [a];
 * - every other numeric point-data array as a column of its name (blanks, separators
 *   and quotes replaced by `_`, a suffix where a name is taken), several components
 *   as name_0 name_1 ..; arrays that are not numeric are left out with a warning.
 * Floating-point values are written in the shortest form that reads back to the same
 * bits; cells are not written. A file that cannot be opened or written is an error.
 *
 * @sa
 * vtkRBFKNNTextReader
 */
#ifndef vtkRBFKNNTextWriter_h
#define vtkRBFKNNTextWriter_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPointSet;

class RBFKNNFILTERS_EXPORT vtkRBFKNNTextWriter : public vtkWriter
{
public:
  static vtkRBFKNNTextWriter* New();
  vtkTypeMacro(vtkRBFKNNTextWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The text file to write. Default empty (an error when the writer runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  enum Separators
  {
    BY_EXTENSION = 0, ///< commas for a .csv file name (any case), spaces otherwise
    COMMA = 1,        ///< `x,y,z`
    SPACE = 2,        ///< `x y z`
  };

  ///@{
  /**
   * How the values of a line are separated: BY_EXTENSION (0, the default), COMMA (1)
   * or SPACE (2).
   */
  vtkSetClampMacro(Separator, int, BY_EXTENSION, SPACE);
  vtkGetMacro(Separator, int);
  void SetSeparatorToByExtension() { this->SetSeparator(BY_EXTENSION); }
  void SetSeparatorToComma() { this->SetSeparator(COMMA); }
  void SetSeparatorToSpace() { this->SetSeparator(SPACE); }
  ///@}

  /// The input, a vtkPointSet (nullptr before one is connected).
  vtkPointSet* GetInput();

protected:
  vtkRBFKNNTextWriter();
  ~vtkRBFKNNTextWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkRBFKNNTextWriter(const vtkRBFKNNTextWriter&) = delete;
  void operator=(const vtkRBFKNNTextWriter&) = delete;

  std::string FileName;
  int Separator = BY_EXTENSION;
};

#endif
