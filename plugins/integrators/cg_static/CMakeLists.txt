pdsim_add_plugin(pdsim_cg_static SOURCES cg_static.cpp)
