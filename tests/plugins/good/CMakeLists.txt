# A well-formed test plugin library: one damage and one microstructure plugin.
pdsim_add_plugin(pdsim_test_good SOURCES good.cpp TEST_ONLY)
