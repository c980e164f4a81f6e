// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a file -> vtkRBFKNNTextReader.
 *
 * The input is written to a temporary file (one a process) and read; the output must
 * be empty after an error, else consistent: one vertex a point, every point-data
 * array one tuple a point. Then it is written back with vtkRBFKNNTextWriter (CSV)
 * and read again: the same number of points and arrays. A crash, a sanitizer report, an
 * allocation over libFuzzer's -rss_limit_mb or an inconsistent output is a finding.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzText; with
 * RBFKNN_FUZZ_REPLAY as RBFKNNFuzzTextReplay, which the ordinary test suite runs on
 * corpus-text/ (Scripts/run-fuzz.sh runs the libFuzzer binary).
 */
#include "vtkRBFKNNTextReader.h"
#include "vtkRBFKNNTextWriter.h"

#include "rbfknnFuzzFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string input = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzText", ".xyz");
  static const std::string output = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzText", "-out.csv");
  return rbfknn_fuzz::ReadWriteRead<vtkRBFKNNTextReader, vtkRBFKNNTextWriter>(
    data, size, input, output, true);
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzTextReplay FILE...
#endif
