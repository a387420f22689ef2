# The Python module (docs/python.md): build/python/pdsim/, a package of
# python/pdsim/*.py and the compiled _pdsim extension, so that
# PYTHONPATH=build/python python3 -c "import pdsim" works from the build.
# Included by the top-level CMakeLists.txt when pybind11 and Python are found.
set(PDSIM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/pdsim)

file(GLOB pdsim_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping; the module is a thin
# layer over the framework's libraries, and keeps the build's own flags.
pybind11_add_module(pdsim_python MODULE NO_EXTRAS ${pdsim_python_sources})
target_link_libraries(pdsim_python PRIVATE pdsim_study)
set_target_properties(pdsim_python PROPERTIES
  OUTPUT_NAME _pdsim
  LIBRARY_OUTPUT_DIRECTORY ${PDSIM_PYTHON_PACKAGE_DIR}
  # The framework libraries in build/lib, from build/python/pdsim/.
  BUILD_RPATH "${PROJECT_BINARY_DIR}/lib"
  # Only the module's init function is exported; the framework's symbols are in its own libraries.
  CXX_VISIBILITY_PRESET hidden)

# The Python half of the package, copied beside the extension on every build.
file(GLOB pdsim_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pdsim/*.py)
set(pdsim_python_copies)
foreach(f ${pdsim_python_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${PDSIM_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${PDSIM_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND pdsim_python_copies ${PDSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(pdsim_python_files ALL DEPENDS ${pdsim_python_copies})
# The module finds the plugins through the build's layout (python/pdsim/__init__.py).
add_dependencies(pdsim_python pdsim_python_files)
get_property(pdsim_plugin_targets GLOBAL PROPERTY PDSIM_PLUGIN_TARGETS)
if(pdsim_plugin_targets)
  add_dependencies(pdsim_python ${pdsim_plugin_targets})
endif()
