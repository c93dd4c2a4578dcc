// A shared library with no glint_plugin_v1: not a Glint plugin.
extern "C" __attribute__((visibility("default"))) int some_other_entry() { return 0; }
