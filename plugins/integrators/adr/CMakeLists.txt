pdsim_add_plugin(pdsim_adr SOURCES adr.cpp)
