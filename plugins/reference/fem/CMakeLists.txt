pdsim_add_plugin(pdsim_fem SOURCES fem.cpp fem_mesh.cpp fem_solver.cpp)
