// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNTextReader
 * @brief   read a text point cloud (XYZ, CSV, Leica PTS) into a point cloud
 *
 * vtkRBFKNNTextReader reads a table of numbers, one point a line, the values separated
 * by commas, semicolons (a decimal comma allowed), or spaces and tabs, as the first row
 * shows; LF or CRLF line ends. Output: a vtkPolyData with one vertex cell per point:
 * - with a header line (`x,y,z`, `X Y Z`, CloudCompare's `//X,Y,Z`, `# x y z`, quoted
 *   names, any case): x y z the points; nx ny nz (Nx .., normal_x ..) the active
 *   `Normals`; r g b (red green blue, a or alpha for RGBA) `RGB` or `RGBA`, the active
 *   scalars; intensity, i or scalar_Intensity `Intensity`; name_0 name_1 .. one array
 *   `name`; any other name an array of that name;
 * - without one, by the number of columns: 3 x y z; 4 x y z Intensity; 6 x y z and
 *   Normals when columns 4-6 are unit vectors, else RGB when they are integers in
 *   0..255; 7 x y z Intensity RGB (Leica PTS); otherwise x y z and arrays column3 ..
 * - a PTS count line (one integer; several for a multi-scan file) is checked against
 *   the rows: a mismatch is a warning and every row is read.
 * The points and every floating-point array are float when float keeps every value of
 * the text (its shortest float text reads back as the same number; UTM coordinates do
 * not), else double; colours that are integers in 0..255 are unsigned char, in
 * 0..65535 unsigned short. Blank lines and comment lines (`#`, `//`) are skipped.
 *
 * A missing, empty or binary file, a line that is not numbers, rows of different
 * lengths or a header without x, y and z is an error naming the file, the line and
 * the problem, with an empty output. Documentation/Formats.md has the details.
 *
 * @sa
 * vtkRBFKNNTextWriter vtkRBFKNNPCDReader
 */
#ifndef vtkRBFKNNTextReader_h
#define vtkRBFKNNTextReader_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class RBFKNNFILTERS_EXPORT vtkRBFKNNTextReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRBFKNNTextReader* New();
  vtkTypeMacro(vtkRBFKNNTextReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The text file to read. Default empty (an error when the reader runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /**
   * 1 if `fileName` opens and its first bytes hold no NUL byte (a text file), else 0.
   * Cheap: it reads the first 4 kB only.
   */
  int CanReadFile(const char* fileName);

protected:
  vtkRBFKNNTextReader();
  ~vtkRBFKNNTextReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkRBFKNNTextReader(const vtkRBFKNNTextReader&) = delete;
  void operator=(const vtkRBFKNNTextReader&) = delete;

  std::string FileName;
};

#endif
