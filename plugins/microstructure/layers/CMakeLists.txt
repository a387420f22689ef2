pdsim_add_plugin(pdsim_layers SOURCES layers.cpp)
