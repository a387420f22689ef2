# The plugin SDK: `cmake --install build --prefix P` puts the core library,
# its headers (those plugins may include, with the generated ABI hash),
# pdsimConfig.cmake with the exported target pdsim::core, and
# pdsim_add_plugin into P.  A plugin project then needs only
#   find_package(pdsim REQUIRED)   (with -DCMAKE_PREFIX_PATH=P)
#   pdsim_add_plugin(<name> SOURCES <files>)
# See docs/writing-a-plugin.md, "Out of tree".
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(pdsim_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pdsim)
install(TARGETS pdsim_core EXPORT pdsimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir ${PDSIM_CORE_HEADER_DIRS})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/include/pdsim/${dir}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pdsim
          PATTERN toml_params.hpp EXCLUDE)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/include/pdsim/plugin/abi_hash.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pdsim/plugin)
install(EXPORT pdsimTargets NAMESPACE pdsim:: DESTINATION ${pdsim_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pdsimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sdk-config/pdsimConfig.cmake
                              INSTALL_DESTINATION ${pdsim_cmake_dir})
# The ABI hash, not the version, decides whether a plugin loads; the version
# file only keeps find_package(pdsim 0.1) honest.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sdk-config/pdsimConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sdk-config/pdsimConfig.cmake
              ${PROJECT_BINARY_DIR}/sdk-config/pdsimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/PdsimPlugin.cmake ${PROJECT_SOURCE_DIR}/cmake/PdsimPluginAbi.cpp
        DESTINATION ${pdsim_cmake_dir})
