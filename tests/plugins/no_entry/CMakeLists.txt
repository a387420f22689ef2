# A plain shared library without the PDSIM_PLUGIN entry point.
pdsim_add_plugin(pdsim_test_no_entry SOURCES no_entry.cpp TEST_ONLY)
