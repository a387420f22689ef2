# An integrator that fails on purpose during a step: it throws, or plants a
# NaN / Inf in a field (tests/robustness/).
pdsim_add_plugin(pdsim_test_faulty_integrator SOURCES faulty_integrator.cpp TEST_ONLY)
