# Built for plugin ABI 999: every host must refuse it, naming both versions.
pdsim_add_plugin(pdsim_test_abi_mismatch SOURCES abi_mismatch.cpp DEFINITIONS PDSIM_PLUGIN_ABI_OVERRIDE=999 TEST_ONLY)
