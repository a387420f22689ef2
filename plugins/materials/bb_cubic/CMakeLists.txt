pdsim_add_plugin(pdsim_bb_cubic SOURCES bb_cubic.cpp)
