// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Point formats 4, 5, 9 and 10 (formats 1, 3, 6 and 8 followed by a 29-byte waveform packet
// descriptor), which no small public file has: files of formats 1, 3, 6 and 8 written by
// vtkRBFKNNLASWriter, their records lengthened by a descriptor and the format changed, read
// back with the same points and arrays as the originals, without warning.
#include "vtkRBFKNNLASWriter.h"

#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include "vtkDoubleArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
using Bytes = std::vector<unsigned char>;

/// `file` with format `format`: 29 zero bytes after each record.
Bytes WithWavePackets(const Bytes& file, int format)
{
  uint32_t offset;
  uint16_t length;
  std::memcpy(&offset, &file[96], 4);
  std::memcpy(&length, &file[105], 2);
  Bytes out(file.begin(), file.begin() + offset);
  out[104] = static_cast<unsigned char>(format);
  rbfknn_test::Poke(out, 105, length + 29u, 2);
  for (size_t at = offset; at + length <= file.size(); at += length)
  {
    out.insert(out.end(), file.begin() + at, file.begin() + at + length);
    out.insert(out.end(), 29, 0);
  }
  return out;
}

bool SameData(vtkPolyData* a, vtkPolyData* b)
{
  if (rbfknn_test::MaxDifference(rbfknn_test::GetPoints(a), rbfknn_test::GetPoints(b)) != 0.0 ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  std::vector<double> x, y;
  rbfknn_test::AppendPointData(a, x);
  rbfknn_test::AppendPointData(b, y);
  return x == y;
}
} // namespace

int TestRBFKNNLASWaveformFormats(int, char*[])
{
  auto cloud = rbfknn_test::MakeCloud(rbfknn_test::UniformBox(300, -5.0, 5.0, 3));
  vtkNew<vtkDoubleArray> time;
  time->SetName("GpsTime");
  vtkNew<vtkUnsignedShortArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedShortArray> nir;
  nir->SetName("NIR");
  for (int i = 0; i < 300; ++i)
  {
    time->InsertNextValue(1000.0 + i);
    rgb->InsertNextTuple3(i, 2 * i, 3 * i);
    nir->InsertNextValue(static_cast<unsigned short>(7 * i));
  }
  cloud->GetPointData()->AddArray(time);
  // (written format, version, with colour, with NIR) -> format with waveform packets
  struct Case
  {
    int Written, Version;
    bool Color, Infrared;
    int Waveform;
  };
  const Case cases[] = { { 1, vtkRBFKNNLASWriter::LAS_1_2, false, false, 4 },
    { 3, vtkRBFKNNLASWriter::LAS_1_2, true, false, 5 },
    { 6, vtkRBFKNNLASWriter::LAS_1_4, false, false, 9 },
    { 8, vtkRBFKNNLASWriter::LAS_1_4, true, true, 10 } };
  for (const Case& c : cases)
  {
    cloud->GetPointData()->RemoveArray("RGB");
    cloud->GetPointData()->RemoveArray("NIR");
    if (c.Color)
    {
      cloud->GetPointData()->AddArray(rgb);
    }
    if (c.Infrared)
    {
      cloud->GetPointData()->AddArray(nir);
    }
    const std::string plain = rbfknn_test::TempFile("format-" + std::to_string(c.Written) + ".las");
    vtkNew<vtkRBFKNNLASWriter> writer;
    writer->SetInputData(cloud);
    writer->SetFileName(plain.c_str());
    writer->SetFileVersion(c.Version);
    writer->Write();
    RBFKNN_CHECK(writer->GetWrittenPointFormat() == c.Written);
    const std::string wave = rbfknn_test::TempFile("format-" + std::to_string(c.Waveform) + ".las");
    rbfknn_test::WriteBytes(wave, WithWavePackets(rbfknn_test::FileBytes(plain), c.Waveform));
    auto original = rbfknn_test::ReadLAS(plain);
    auto read = rbfknn_test::ReadLAS(wave);
    RBFKNN_CHECK(!read.Error && !read.Warning);
    RBFKNN_CHECK(read.Reader->GetPointDataFormat() == c.Waveform);
    RBFKNN_CHECK(read.Output->GetNumberOfPoints() == 300);
    RBFKNN_CHECK(SameData(original.Output, read.Output));
    RBFKNN_CHECK((read.Output->GetPointData()->GetArray("NIR") != nullptr) == c.Infrared);
    RBFKNN_CHECK((read.Output->GetPointData()->GetArray("RGB") != nullptr) == c.Color);
    RBFKNN_CHECK(rbfknn_test::Value(read.Output, "GpsTime", 299) == 1299.0);
    std::printf("format %d (from %d): 300 points, %d arrays, as the original\n", c.Waveform,
      c.Written, read.Output->GetPointData()->GetNumberOfArrays());
  }
  return EXIT_SUCCESS;
}
