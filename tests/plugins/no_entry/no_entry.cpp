// Test library without PDSIM_PLUGIN: a valid shared object that is not a
// plugin.  The host must refuse it and say that the entry point is missing.
extern "C" __attribute__((visibility("default"))) int pdsim_test_not_a_plugin() {
  return 42;
}
