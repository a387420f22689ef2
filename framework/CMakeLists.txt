# The framework, in four libraries (core <- parallel <- run <- study):
#   pdsim_core   lattice, bonds, kernels, materials, the plugin interfaces and
#                registry, params, the scene schema and validation, the model.
#                Plugins link this alone; its installed headers name neither
#                toml++ nor VTK (cmake/PdsimSdk.cmake installs them).
#   pdsim_run    the run of one scene: Simulation, boundary conditions, the
#                stable step, outputs (VTK frames, pictures), checkpoints;
#                a scene split over ranks talks to them through pdsim_parallel.
#   pdsim_parallel  the ranks of an MPI job, or one process (docs/mpi.md):
#                the only library that links MPI.
#   pdsim_study  studies, pdsim compare, reports and plots: for the apps and
#                tests only.
# Sources stay in their folders; each library takes whole folders of src/.
set(PDSIM_FRAMEWORK_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(PDSIM_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated/include)
function(pdsim_framework_sources out)
  set(files)
  foreach(dir ${ARGN})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND files ${found})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# The headers a plugin may include, hashed into the plugin ABI
# (cmake/PdsimAbiHash.cmake) and installed with the SDK.
set(PDSIM_CORE_HEADER_DIRS core geometry interfaces kernels lattice materials model params plugin util)
set(PDSIM_CORE_HEADERS)
foreach(dir ${PDSIM_CORE_HEADER_DIRS})
  file(GLOB_RECURSE found CONFIGURE_DEPENDS ${PDSIM_FRAMEWORK_INCLUDE}/pdsim/${dir}/*.hpp)
  list(APPEND PDSIM_CORE_HEADERS ${found})
endforeach()
# Only the scene loader builds Params from TOML tables: not for plugins.
list(REMOVE_ITEM PDSIM_CORE_HEADERS ${PDSIM_FRAMEWORK_INCLUDE}/pdsim/params/toml_params.hpp)
list(SORT PDSIM_CORE_HEADERS)
set(PDSIM_CORE_HEADER_DIRS ${PDSIM_CORE_HEADER_DIRS} PARENT_SCOPE)

# pdsim/plugin/abi_hash.hpp: the plugin ABI, a hash of those headers and of
# the flags that change what they compile to, remade whenever one changes.
get_target_property(pdsim_toml_options tomlplusplus::tomlplusplus INTERFACE_COMPILE_OPTIONS)
string(JOIN " " PDSIM_ABI_DESCRIPTION
       "${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}" "C++${CMAKE_CXX_STANDARD}"
       ${PDSIM_ABI_FLAGS} "sanitize=${PDSIM_SANITIZE}" "toml:${pdsim_toml_options}")
set(PDSIM_ABI_DESCRIPTION "${PDSIM_ABI_DESCRIPTION}" PARENT_SCOPE)
string(JOIN " " PDSIM_ABI_FLAGS_TEXT ${PDSIM_ABI_FLAGS})
set(PDSIM_ABI_FLAGS_TEXT "${PDSIM_ABI_FLAGS_TEXT}" PARENT_SCOPE)
set(pdsim_abi_header ${PDSIM_GENERATED_INCLUDE}/pdsim/plugin/abi_hash.hpp)
set(pdsim_abi_inputs ${CMAKE_CURRENT_BINARY_DIR}/abi_inputs.txt)
string(JOIN "\n" pdsim_abi_list ${PDSIM_CORE_HEADERS})
file(CONFIGURE OUTPUT ${pdsim_abi_inputs} CONTENT "${pdsim_abi_list}\n")
add_custom_command(
  OUTPUT ${pdsim_abi_header}
  COMMAND ${CMAKE_COMMAND} -DHEADER_LIST=${pdsim_abi_inputs} -DHEADER_ROOT=${PDSIM_FRAMEWORK_INCLUDE}
          "-DDESCRIPTION=${PDSIM_ABI_DESCRIPTION}" -DOUTPUT=${pdsim_abi_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/PdsimAbiHash.cmake
  DEPENDS ${PDSIM_CORE_HEADERS} ${pdsim_abi_inputs} ${PROJECT_SOURCE_DIR}/cmake/PdsimAbiHash.cmake
  COMMENT "Hashing the core headers and flags into the plugin ABI"
  VERBATIM)

pdsim_framework_sources(core_sources core geometry lattice materials model params plugin scene util)
add_library(pdsim_core SHARED ${core_sources} ${pdsim_abi_header})
target_include_directories(pdsim_core
  PUBLIC $<BUILD_INTERFACE:${PDSIM_FRAMEWORK_INCLUDE}> $<BUILD_INTERFACE:${PDSIM_GENERATED_INCLUDE}>
         $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdsim_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX Boost::headers
  PRIVATE tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})
# Boost.DLL on std::filesystem, so no Boost.Filesystem library is needed.
target_compile_definitions(pdsim_core PUBLIC BOOST_DLL_USE_STD_FS)
# Out of tree (the SDK), plugins compile with the flags of this build that
# decide the numbers and enter the ABI hash (PDSIM_ABI_FLAGS in
# CMakeLists.txt); in tree every target has them already.
target_compile_options(pdsim_core INTERFACE $<INSTALL_INTERFACE:${PDSIM_ABI_FLAGS}>)
target_compile_features(pdsim_core PUBLIC cxx_std_20)
set_target_properties(pdsim_core PROPERTIES EXPORT_NAME core)
# The name plugins link, in tree and out of tree (cmake/PdsimPlugin.cmake).
add_library(pdsim::core ALIAS pdsim_core)

# The core with its scene layer headers (pdsim/scene, pdsim/params/toml_params.hpp),
# which expose toml++: for the programs and libraries of this tree, never plugins.
add_library(pdsim_core_internal INTERFACE)
target_link_libraries(pdsim_core_internal INTERFACE pdsim_core tomlplusplus::tomlplusplus)


# pdsim_parallel: the ranks of an MPI job, or one process (pdsim/parallel/ranks.hpp).
# Only this library includes mpi.h; the others see the interface.
set(parallel_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/parallel/launcher.cpp)
if(PDSIM_MPI)
  list(APPEND parallel_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/parallel/mpi_ranks.cpp)
else()
  list(APPEND parallel_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/parallel/single_rank.cpp)
endif()
add_library(pdsim_parallel SHARED ${parallel_sources})
target_link_libraries(pdsim_parallel PUBLIC pdsim_core)
if(PDSIM_MPI)
  target_link_libraries(pdsim_parallel PRIVATE MPI::MPI_CXX)
endif()

# pdsim_run: a scene split over the ranks talks to them through pdsim_parallel.
pdsim_framework_sources(run_sources run output)
add_library(pdsim_run SHARED ${run_sources})
target_include_directories(pdsim_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdsim_run PUBLIC pdsim_core_internal pdsim_parallel PRIVATE nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS pdsim_run MODULES ${VTK_LIBRARIES})

pdsim_framework_sources(study_sources study compare)
add_library(pdsim_study SHARED ${study_sources})
target_include_directories(pdsim_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Contact sheets read frames and draw with VTK.
target_link_libraries(pdsim_study PUBLIC pdsim_run pdsim_parallel PRIVATE nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS pdsim_study MODULES ${VTK_LIBRARIES})

set_target_properties(pdsim_core pdsim_run pdsim_parallel pdsim_study PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
