// A plugin that says it was built against the next ABI version: the loader refuses it, naming both, and its
// registration never runs.
#include <glint/Plugin.h>

extern "C" GLINT_API int glint_plugin_v1(int, glint::PluginRegistrar*) { return GLINT_ABI_VERSION + 1; }
