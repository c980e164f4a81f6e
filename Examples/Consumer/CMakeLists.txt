# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# A minimal program that uses RBFKNN through its CMake package:
#   cmake -S Examples/Consumer -B consumer-build -DRBFKNN_DIR=<build or prefix>/lib/cmake/rbfknn
#   cmake --build consumer-build && consumer-build/rbfknn_consumer
cmake_minimum_required(VERSION 3.16)
project(RBFKNNConsumer LANGUAGES C CXX)

find_package(RBFKNN REQUIRED)

add_executable(rbfknn_consumer consumer.cxx)
target_link_libraries(rbfknn_consumer PRIVATE RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_features(rbfknn_consumer PRIVATE cxx_std_11)
