# pmb_conical, an out-of-tree material plugin (docs/writing-a-material.md).
#
# Out of tree, against an installed pdsim SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pdsim prefix> && cmake --build build
#   pdsim run --plugin-path build bulk_stiffness.toml
# In the pdsim tree, tests/CMakeLists.txt adds this folder and the plugin is
# built as a test-only plugin that the GoogleTest of tests/physics loads.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(pmb_conical LANGUAGES CXX)
endif()
if(NOT TARGET pdsim_core)
  find_package(pdsim 0.1 REQUIRED)  # -DCMAKE_PREFIX_PATH=<the SDK prefix>
endif()

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  pdsim_add_plugin(pdsim_pmb_conical SOURCES pmb_conical.cpp)
else()
  pdsim_add_plugin(pdsim_pmb_conical SOURCES pmb_conical.cpp TEST_ONLY)
endif()
