// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a file -> vtkRBFKNNPCDReader.
 *
 * The input is written to a temporary file (one a process) and read; the output must
 * be empty after an error, else consistent: one vertex a point, every point-data
 * array one tuple a point. Then it is written back with vtkRBFKNNPCDWriter (binary)
 * and read again: the same number of points. A crash, a sanitizer report, an
 * allocation over libFuzzer's -rss_limit_mb or an inconsistent output is a finding.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzPCD; with
 * RBFKNN_FUZZ_REPLAY as RBFKNNFuzzPCDReplay, which the ordinary test suite runs on
 * corpus-pcd/ (Scripts/run-fuzz.sh runs the libFuzzer binary).
 */
#include "vtkRBFKNNPCDReader.h"
#include "vtkRBFKNNPCDWriter.h"

#include "rbfknnFuzzFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string input = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzPCD", ".pcd");
  static const std::string output = rbfknn_fuzz::TemporaryFile("RBFKNNFuzzPCD", "-out.pcd");
  return rbfknn_fuzz::ReadWriteRead<vtkRBFKNNPCDReader, vtkRBFKNNPCDWriter>(
    data, size, input, output, false);
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzPCDReplay FILE...
#endif
