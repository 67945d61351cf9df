// A shared library that is not an opspace plugin: it exports no opspace_plugin_info.
extern "C" __attribute__((visibility("default"))) int opspace_test_not_a_plugin() {
  return 42;
}
