# One folder per plugin; each builds one shared library that pdsim loads at
# run time.  To add a plugin, copy a sibling folder (see README.md).
file(GLOB PDSIM_PLUGIN_FAMILIES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(family ${PDSIM_PLUGIN_FAMILIES})
  if(IS_DIRECTORY ${family})
    file(GLOB plugin_dirs LIST_DIRECTORIES true ${family}/*)
    foreach(dir ${plugin_dirs})
      if(EXISTS ${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
      endif()
    endforeach()
  endif()
endforeach()
