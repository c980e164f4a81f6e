// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a file -> vtkRBFKNNPLYReader.
 *
 * The input is written to a temporary file (one a process) and read; the output must
 * be empty after an error, else consistent: one vertex a point, every point-data
 * array one tuple a point. Then it is written back with vtkRBFKNNPLYWriter (binary)
 * and read again: the same number of points. A crash, a sanitizer report, an
 * allocation over libFuzzer's -rss_limit_mb or an inconsistent output is a finding.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzPLY; with
 * RBFKNN_FUZZ_REPLAY as RBFKNNFuzzPLYReplay, which the ordinary test suite runs on
 * corpus-ply/ (Scripts/run-fuzz.sh runs the libFuzzer binary).
 */
#include "vtkRBFKNNPLYReader.h"
#include "vtkRBFKNNPLYWriter.h"

#include "rbfknnFuzzFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string input = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzPLY", ".ply");
  static const std::string output = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzPLY", "-out.ply");
  return rbfknn_fuzz::ReadWriteRead<vtkRBFKNNPLYReader, vtkRBFKNNPLYWriter>(
    data, size, input, output, false);
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzPLYReplay FILE...
#endif
