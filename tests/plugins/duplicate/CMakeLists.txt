# Registers names that the real plugins and test_good already use.
pdsim_add_plugin(pdsim_test_duplicate SOURCES duplicate.cpp TEST_ONLY)
