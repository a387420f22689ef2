# A plugin whose factory throws while the scene is being set up.
pdsim_add_plugin(pdsim_test_throwing SOURCES throwing.cpp TEST_ONLY)
