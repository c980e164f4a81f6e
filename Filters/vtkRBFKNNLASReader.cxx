// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNLASReader.h"

#include "rbfknnIOLAS.h"
#include "rbfknnSharedOutput.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

vtkStandardNewMacro(vtkRBFKNNLASReader);

namespace
{
using namespace rbfknn::detail;

/// True when `name` ends in .laz, in any case.
bool HasLAZExtension(const std::string& name)
{
  if (name.size() < 4)
  {
    return false;
  }
  std::string tail = name.substr(name.size() - 4);
  std::transform(
    tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == ".laz";
}

/// The point records of a checked header, read in chunks into points and arrays.
class RecordReader
{
public:
  RecordReader(std::ifstream& file, const LASHeader& header)
    : File(file)
    , Header(header)
  {
    GetLASRecordLayout(header.Format, this->Layout);
  }

  /// Read every record; "" or what went wrong. `progress` gets the fraction done.
  template <typename Progress>
  std::string Read(vtkDoubleArray* points, LASPointArrays& arrays, Progress&& progress)
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Header.PointCount);
    const vtkIdType chunk = 65536;
    std::vector<unsigned char> buffer(
      static_cast<size_t>(std::min(n, chunk)) * this->Header.RecordLength);
    this->File.seekg(this->Header.OffsetToPointData);
    LASPoint point;
    double* xyz = points->GetPointer(0);
    for (vtkIdType first = 0; first < n; first += chunk)
    {
      const vtkIdType count = std::min(chunk, n - first);
      const std::streamsize bytes = static_cast<std::streamsize>(count) * this->Header.RecordLength;
      if (!this->File.read(reinterpret_cast<char*>(buffer.data()), bytes))
      {
        return "reading point " + std::to_string(first) + " failed (" + std::strerror(errno) + ")";
      }
      for (vtkIdType i = 0; i < count; ++i)
      {
        DecodeLASPoint(buffer.data() + i * this->Header.RecordLength, this->Layout, point);
        for (int c = 0; c < 3; ++c)
        {
          xyz[3 * (first + i) + c] = point.XYZ[c] * this->Header.Scale[c] + this->Header.Offset[c];
        }
        arrays.Store(first + i, point);
      }
      progress(static_cast<double>(first + count) / n);
    }
    return std::string();
  }

private:
  std::ifstream& File;
  const LASHeader& Header;
  LASRecordLayout Layout;
};
} // namespace

vtkRBFKNNLASReader::vtkRBFKNNLASReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkRBFKNNLASReader::~vtkRBFKNNLASReader()
{
  this->SetFileName(nullptr);
}

int vtkRBFKNNLASReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string problem = this->ReadFile(output);
  if (!problem.empty())
  {
    output->Initialize();
    this->VersionMajor = this->VersionMinor = this->PointDataFormat = 0;
    this->PointRecordLength = 0;
    this->NumberOfPointRecords = 0;
    vtkErrorMacro(<< "Cannot read the LAS file \"" << (this->FileName ? this->FileName : "")
                  << "\": " << problem << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  return 1;
}

std::string vtkRBFKNNLASReader::ReadFile(vtkPolyData* output)
{
  if (!this->FileName || !*this->FileName)
  {
    return "no FileName was given";
  }
  if (HasLAZExtension(this->FileName))
  {
    return LAZMessage();
  }
  std::ifstream file(this->FileName, std::ios::binary | std::ios::ate);
  if (!file)
  {
    return std::string("it cannot be opened (") + std::strerror(errno) + ")";
  }
  const std::streamoff end = file.tellg();
  const uint64_t fileSize = end > 0 ? static_cast<uint64_t>(end) : 0;
  // The header: checked whole before anything is allocated.
  std::vector<unsigned char> bytes(
    static_cast<size_t>(std::min<uint64_t>(fileSize, LASHeaderSize14)));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
  {
    return "its header cannot be read";
  }
  LASHeader header;
  std::string warnings;
  const std::string problem =
    DecodeLASHeader(bytes.data(), bytes.size(), fileSize, header, warnings);
  if (!problem.empty())
  {
    return problem;
  }
  if (!warnings.empty())
  {
    vtkWarningMacro(<< "LAS file \"" << this->FileName << "\": " << warnings);
  }
  // The points and the arrays.
  LASRecordLayout layout;
  GetLASRecordLayout(header.Format, layout);
  const vtkIdType n = static_cast<vtkIdType>(header.PointCount);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  LASPointArrays arrays;
  arrays.Allocate(layout, n);
  RecordReader reader(file, header);
  const std::string failed =
    reader.Read(xyz, arrays, [this](double fraction) { this->UpdateProgress(fraction); });
  if (!failed.empty())
  {
    return failed;
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  output->SetPoints(points);
  output->SetVerts(MakeVertexCells(n));
  arrays.AddTo(output->GetPointData());

  this->VersionMajor = header.VersionMajor;
  this->VersionMinor = header.VersionMinor;
  this->PointDataFormat = header.Format;
  this->PointRecordLength = header.RecordLength;
  this->NumberOfPointRecords = n;
  std::copy(header.Scale, header.Scale + 3, this->Scale);
  std::copy(header.Offset, header.Offset + 3, this->Offset);
  return std::string();
}

void vtkRBFKNNLASReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Version: " << this->VersionMajor << "." << this->VersionMinor << "\n";
  os << indent << "PointDataFormat: " << this->PointDataFormat << "\n";
  os << indent << "PointRecordLength: " << this->PointRecordLength << "\n";
  os << indent << "NumberOfPointRecords: " << this->NumberOfPointRecords << "\n";
  os << indent << "Scale: " << this->Scale[0] << " " << this->Scale[1] << " " << this->Scale[2]
     << "\n";
  os << indent << "Offset: " << this->Offset[0] << " " << this->Offset[1] << " " << this->Offset[2]
     << "\n";
}
