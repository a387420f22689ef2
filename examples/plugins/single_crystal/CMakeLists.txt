cmake_minimum_required(VERSION 3.20)
project(pdsim_single_crystal LANGUAGES CXX)
find_package(pdsim 0.1 REQUIRED)  # -DCMAKE_PREFIX_PATH=<the SDK prefix>
pdsim_add_plugin(pdsim_single_crystal SOURCES single_crystal.cpp)
