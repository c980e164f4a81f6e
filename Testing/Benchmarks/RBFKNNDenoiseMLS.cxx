// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * RBFKNNDenoise's PCL peer, a program of its own: Debian's libpcl_surface links VTK 9.1,
 * and two VTKs in one process (it and ParaView's) crash when the process exits.
 *
 *   RBFKNNDenoiseMLS in.bin out.bin radius threads
 *
 * in.bin and out.bin: a uint64 point count, then x, y, z of each point as doubles.
 * It runs pcl::MovingLeastSquares (polynomial order 2, SIMPLE projection, no upsampling,
 * search radius `radius`, `threads` OpenMP threads) and prints its time in seconds.
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/mls.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc != 5)
  {
    std::fprintf(stderr, "usage: %s in.bin out.bin radius threads\n", argv[0]);
    return EXIT_FAILURE;
  }
  const double radius = std::atof(argv[3]);
  const int threads = std::atoi(argv[4]);
  std::FILE* in = std::fopen(argv[1], "rb");
  std::uint64_t n = 0;
  if (!in || std::fread(&n, sizeof(n), 1, in) != 1 || n > (1ULL << 32) || !(radius > 0) ||
    threads < 1)
  {
    std::fprintf(stderr, "RBFKNNDenoiseMLS: bad input file or arguments\n");
    return EXIT_FAILURE;
  }
  std::vector<double> xyz(3 * n);
  const bool complete = std::fread(xyz.data(), sizeof(double), xyz.size(), in) == xyz.size();
  std::fclose(in);
  if (!complete)
  {
    std::fprintf(stderr, "RBFKNNDenoiseMLS: %s is shorter than its point count\n", argv[1]);
    return EXIT_FAILURE;
  }
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(n);
  for (std::uint64_t i = 0; i < n; ++i)
  {
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(xyz[3 * i]), static_cast<float>(xyz[3 * i + 1]),
      static_cast<float>(xyz[3 * i + 2]));
  }
  const auto start = std::chrono::steady_clock::now();
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(cloud);
  mls.setPolynomialOrder(2);
  mls.setProjectionMethod(pcl::MLSResult::SIMPLE);
  mls.setSearchRadius(radius);
  mls.setNumberOfThreads(static_cast<unsigned int>(threads));
  pcl::PointCloud<pcl::PointXYZ> result;
  mls.process(result);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::FILE* out = std::fopen(argv[2], "wb");
  const std::uint64_t m = result.size();
  bool written = out && std::fwrite(&m, sizeof(m), 1, out) == 1;
  for (const auto& p : result)
  {
    const double q[3] = { p.x, p.y, p.z };
    written = written && std::fwrite(q, sizeof(double), 3, out) == 3;
  }
  written = out && std::fclose(out) == 0 && written;
  if (!written)
  {
    std::fprintf(stderr, "RBFKNNDenoiseMLS: cannot write %s\n", argv[2]);
    return EXIT_FAILURE;
  }
  std::printf("%.6f\n", seconds);
  return EXIT_SUCCESS;
}
