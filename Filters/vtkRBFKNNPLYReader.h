// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNPLYReader
 * @brief   read the vertices of a PLY file into a point cloud, every vertex property kept
 *
 * vtkRBFKNNPLYReader reads PLY 1.0 files, ascii, binary_little_endian or
 * binary_big_endian, with any scalar vertex properties of any PLY type (char, uchar,
 * short, ushort, int, uint, float, double, or int8 ... float64). Output: a vtkPolyData
 * with one vertex cell per point, so that it renders as a cloud:
 * - the points from x y z, float if the three are float, else double;
 * - nx ny nz (or normal_x normal_y normal_z) of float or double as the 3-component
 *   `Normals`, the active normals;
 * - red green blue [alpha] (or r g b [a], diffuse_red ... [diffuse_alpha]) of uchar as
 *   the unsigned char array `RGB` (3 components) or `RGBA` (4), the active scalars, as
 *   vtkRBFKNNPCDReader names them;
 * - NAME_0, NAME_1 ... (consecutive, one type) as one array NAME with as many
 *   components, which is how vtkRBFKNNPLYWriter writes a multi-component array;
 * - every other scalar vertex property as a 1-component array of its name and type;
 * - the header's comment and obj_info lines as the field data string arrays
 *   `Comments` and `ObjInfo`.
 * List properties and every other element (faces, edges, anything) are skipped: a
 * mesh gives its vertices as a point cloud.
 *
 * The header's counts are checked against the file's size before anything is
 * allocated: a missing, truncated or corrupt file, an unknown type, a file without a
 * vertex element or without x y z is an error naming the file and the problem, with
 * an empty output. Documentation/Formats.md has the details.
 *
 * @sa
 * vtkRBFKNNPLYWriter vtkRBFKNNPCDReader
 */
#ifndef vtkRBFKNNPLYReader_h
#define vtkRBFKNNPLYReader_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class RBFKNNFILTERS_EXPORT vtkRBFKNNPLYReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRBFKNNPLYReader* New();
  vtkTypeMacro(vtkRBFKNNPLYReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The PLY file to read. Default empty (an error when the reader runs).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /**
   * 1 if `fileName` opens and its first line is `ply`, else 0. Cheap: it reads the
   * first line only.
   */
  int CanReadFile(const char* fileName);

protected:
  vtkRBFKNNPLYReader();
  ~vtkRBFKNNPLYReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkRBFKNNPLYReader(const vtkRBFKNNPLYReader&) = delete;
  void operator=(const vtkRBFKNNPLYReader&) = delete;

  std::string FileName;
};

#endif
