add_subdirectory(pdsim)
