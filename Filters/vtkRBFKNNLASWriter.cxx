// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNLASWriter.h"

#include "rbfknnIOLAS.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRBFKNNLASWriter);

namespace
{
using namespace rbfknn::detail;

/// The bounds of finite points, or the index of the first point that is not finite.
struct Bounds
{
  double Min[3] = { 0.0, 0.0, 0.0 };
  double Max[3] = { 0.0, 0.0, 0.0 };
  vtkIdType NonFinite = -1;
};

Bounds FiniteBounds(vtkPoints* points)
{
  Bounds b;
  const vtkIdType n = points->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(p[c]))
      {
        b.NonFinite = i;
        return b;
      }
      b.Min[c] = i == 0 ? p[c] : std::min(b.Min[c], p[c]);
      b.Max[c] = i == 0 ? p[c] : std::max(b.Max[c], p[c]);
    }
  }
  return b;
}

/// The scale: the smallest power of ten s with extent / s <= 1e9 (0.001 for extent 0).
double ChooseScale(double extent)
{
  if (!(extent > 0.0))
  {
    return 0.001;
  }
  double s = std::pow(10.0, std::ceil(std::log10(extent / 1e9)));
  // log10 may round across a power of ten: keep extent / s within 1e9.
  while (extent / s > 1e9)
  {
    s *= 10.0;
  }
  return s;
}

/// The point format of `version` for the arrays present.
int ChooseFormat(int version, const LASPointArrays& arrays)
{
  if (version == vtkRBFKNNLASWriter::LAS_1_2)
  {
    return (arrays.HasGpsTime() ? 1 : 0) + (arrays.HasRGB() ? 2 : 0);
  }
  return arrays.HasNIR() ? 8 : arrays.HasRGB() ? 7 : 6;
}

/// The records of a point set, encoded in chunks, with what the header counts.
class RecordWriter
{
public:
  RecordWriter(vtkPointSet* input, const LASRecordLayout& layout, LASHeader& header)
    : Input(input)
    , Layout(layout)
    , Header(header)
  {
    this->Arrays.Find(input->GetPointData());
  }

  /// Write every record to `file`; false when the stream fails.
  bool Write(std::ofstream& file)
  {
    const vtkIdType n = this->Input->GetNumberOfPoints();
    const vtkIdType chunk = 65536;
    const int length = this->Layout.MinimumLength;
    std::vector<unsigned char> buffer(static_cast<size_t>(std::min(n, chunk)) * length);
    const int returns = this->Layout.Extended ? 15 : 5;
    int32_t lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    for (vtkIdType first = 0; first < n; first += chunk)
    {
      const vtkIdType count = std::min(chunk, n - first);
      for (vtkIdType i = 0; i < count; ++i)
      {
        LASPoint point;
        this->Quantize(first + i, point);
        this->Arrays.Load(first + i, point);
        EncodeLASPoint(point, this->Layout, buffer.data() + i * length);
        for (int c = 0; c < 3; ++c)
        {
          lo[c] = first + i == 0 ? point.XYZ[c] : std::min(lo[c], point.XYZ[c]);
          hi[c] = first + i == 0 ? point.XYZ[c] : std::max(hi[c], point.XYZ[c]);
        }
        const int r = std::min<int>(point.ReturnNumber, this->Layout.Extended ? 15 : 7);
        if (r >= 1 && r <= returns)
        {
          ++this->Header.PointsByReturn[r - 1];
        }
      }
      if (!file.write(reinterpret_cast<const char*>(buffer.data()),
            static_cast<std::streamsize>(count) * length))
      {
        return false;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      this->Header.Min[c] = lo[c] * this->Header.Scale[c] + this->Header.Offset[c];
      this->Header.Max[c] = hi[c] * this->Header.Scale[c] + this->Header.Offset[c];
    }
    return true;
  }

private:
  void Quantize(vtkIdType i, LASPoint& point) const
  {
    double p[3];
    this->Input->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      const double steps = std::round((p[c] - this->Header.Offset[c]) / this->Header.Scale[c]);
      point.XYZ[c] = static_cast<int32_t>(std::max(-2147483648.0, std::min(steps, 2147483647.0)));
    }
  }

  vtkPointSet* Input;
  const LASRecordLayout& Layout;
  LASHeader& Header;
  LASPointArrays Arrays;
};
} // namespace

vtkRBFKNNLASWriter::vtkRBFKNNLASWriter() = default;

vtkRBFKNNLASWriter::~vtkRBFKNNLASWriter()
{
  this->SetFileName(nullptr);
}

vtkPointSet* vtkRBFKNNLASWriter::GetInput()
{
  return vtkPointSet::SafeDownCast(this->Superclass::GetInput());
}

int vtkRBFKNNLASWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkRBFKNNLASWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string problem = this->WriteFile(this->GetInput());
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot write the LAS file \"" << (this->FileName ? this->FileName : "")
                  << "\": " << problem << ".");
    if (this->GetErrorCode() == vtkErrorCode::NoError)
    {
      this->SetErrorCode(vtkErrorCode::UnknownError);
    }
  }
}

std::string vtkRBFKNNLASWriter::WriteFile(vtkPointSet* input)
{
  if (!this->FileName || !*this->FileName)
  {
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return "no FileName was given";
  }
  if (!input)
  {
    return "there is no vtkPointSet input";
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (this->FileVersion == LAS_1_2 && static_cast<uint64_t>(n) > UINT32_MAX)
  {
    return "LAS 1.2 counts at most 2^32 - 1 points; write LAS 1.4";
  }
  const Bounds bounds = n > 0 ? FiniteBounds(input->GetPoints()) : Bounds();
  if (bounds.NonFinite >= 0)
  {
    return "point " + std::to_string(bounds.NonFinite) + " has a NaN or infinite coordinate";
  }
  double extent = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    extent = std::max(extent, bounds.Max[c] - bounds.Min[c]);
  }
  if (!std::isfinite(extent))
  {
    return "the points' extent overflows a double";
  }

  LASHeader header;
  header.VersionMinor = this->FileVersion == LAS_1_2 ? 2 : 4;
  // LAS 1.4 with formats 6-10 must flag its coordinate system as WKT (bit 4).
  header.GlobalEncoding = this->FileVersion == LAS_1_2 ? 0 : 16;
  header.HeaderSize = header.VersionMinor >= 4 ? LASHeaderSize14 : LASHeaderSize12;
  header.OffsetToPointData = header.HeaderSize;
  header.PointCount = static_cast<uint64_t>(n);
  for (int c = 0; c < 3; ++c)
  {
    header.Scale[c] = ChooseScale(extent);
    header.Offset[c] = bounds.Min[c];
    if (!LASQuantizationIsFinite(header.Scale[c], header.Offset[c]))
    {
      return "the points' coordinates are too large for LAS's scaled 32-bit integers";
    }
  }
  LASPointArrays arrays;
  arrays.Find(input->GetPointData());
  header.Format = ChooseFormat(this->FileVersion, arrays);
  LASRecordLayout layout;
  GetLASRecordLayout(header.Format, layout);
  header.RecordLength = static_cast<uint16_t>(layout.MinimumLength);

  std::ofstream file(this->FileName, std::ios::binary | std::ios::trunc);
  if (!file)
  {
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return std::string("it cannot be opened for writing (") + std::strerror(errno) + ")";
  }
  // The header twice: its place first, then its counts and bounds after the records.
  std::vector<unsigned char> bytes = EncodeLASHeader(header);
  file.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  RecordWriter records(input, layout, header);
  bool written = file && records.Write(file);
  bytes = EncodeLASHeader(header);
  written = written && file.seekp(0) &&
    file.write(
      reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!written || !file)
  {
    std::remove(this->FileName);
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return "writing it failed (disk full?)";
  }
  this->WrittenPointFormat = header.Format;
  std::copy(header.Scale, header.Scale + 3, this->WrittenScale);
  std::copy(header.Offset, header.Offset + 3, this->WrittenOffset);
  return std::string();
}

void vtkRBFKNNLASWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileVersion: " << (this->FileVersion == LAS_1_2 ? "LAS 1.2" : "LAS 1.4") << "\n";
  os << indent << "WrittenPointFormat: " << this->WrittenPointFormat << "\n";
  os << indent << "WrittenScale: " << this->WrittenScale[0] << " " << this->WrittenScale[1] << " "
     << this->WrittenScale[2] << "\n";
  os << indent << "WrittenOffset: " << this->WrittenOffset[0] << " " << this->WrittenOffset[1]
     << " " << this->WrittenOffset[2] << "\n";
}
