cmake_minimum_required(VERSION 3.20)
project(pdsim VERSION 0.1.0 LANGUAGES CXX)

# pdsim: peridynamics for fracture in cubic crystals.  See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PDSIM_BUILD_BENCHMARKS "Build the Google Benchmark cases" ON)
option(PDSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(PDSIM_FUZZ "Build the libFuzzer scene target (needs clang)" OFF)
option(PDSIM_PYTHON "Build the Python module into build/python/pdsim (when pybind11 and Python are found)" ON)
set(PDSIM_ARCH "native" CACHE STRING
    "Target CPU for the numerical kernels: 'native' (this machine, AVX-512 where present) or 'portable' (x86-64-v2)")

# Layout promised by the README: build/bin/pdsim and build/lib/pdsim/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(PDSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/pdsim/plugins)
set(PDSIM_TEST_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/pdsim/test-plugins)

add_compile_options(-Wall -Wextra)
# The bond kernels call std::sqrt in their inner loops; without errno
# semantics GCC turns them into vector square roots (vsqrtpd).  Nothing in
# pdsim reads errno after a math call.
set(PDSIM_ABI_FLAGS -fno-math-errno)
# No contraction of a*b+c into FMA: the two ends of a bond compute its
# extension in different loops (vector body, remainder, deep or shallow
# segment) and must get bitwise the same number, or a bond could break on
# one side only.  Contraction makes the result depend on the code path.
list(APPEND PDSIM_ABI_FLAGS -ffp-contract=off)
if(PDSIM_ARCH STREQUAL "native")
  list(APPEND PDSIM_ABI_FLAGS -march=native)
elseif(PDSIM_ARCH STREQUAL "portable")
  list(APPEND PDSIM_ABI_FLAGS -march=x86-64-v2)
else()
  message(FATAL_ERROR "PDSIM_ARCH must be 'native' or 'portable', not '${PDSIM_ARCH}'")
endif()
# These flags decide the numbers the kernels (inline, in the headers plugins
# compile) produce: they are part of the plugin ABI hash and travel with the
# SDK's pdsim::core target (framework/CMakeLists.txt).
add_compile_options(${PDSIM_ABI_FLAGS})
if(PDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage RenderingFreeType)
# MPI (docs/mpi.md): on where OpenMPI is installed; without it pdsim is one
# process and everything but `mpirun` works the same.
find_package(MPI COMPONENTS CXX QUIET)
option(PDSIM_MPI "Build with MPI, to run under mpirun (docs/mpi.md)" ${MPI_CXX_FOUND})
if(PDSIM_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "PDSIM_MPI=ON, but no MPI for C++ was found (install libopenmpi-dev, or -DPDSIM_MPI=OFF)")
endif()
if(PDSIM_MPI)
  find_program(PDSIM_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  message(STATUS "pdsim: MPI on (MPI ${MPI_CXX_VERSION}), tests through ${PDSIM_MPIEXEC}")
else()
  message(STATUS "pdsim: MPI off: one process")
endif()

include(cmake/PdsimPlugin.cmake)

add_subdirectory(framework)
include(cmake/PdsimSdk.cmake)
add_subdirectory(plugins)
add_subdirectory(apps)

# The Python module (docs/python.md).  Debian's python3 first: a python3
# earlier on PATH (pyenv, a virtualenv) may lack numpy and pytest, and the
# module must match the interpreter that imports it.  Without pybind11 or
# the Python headers the rest builds as before.
if(PDSIM_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pdsim: the Python module is not built (needs pybind11 and the Python headers: scripts/install-deps.sh)")
    set(PDSIM_PYTHON OFF)
  endif()
endif()

if(PDSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PDSIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(PDSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
