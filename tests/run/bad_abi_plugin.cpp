// A plugin built for another plugin ABI: forage must refuse it before registering anything.
#include <forage/plugin.h>

extern "C" int forage_plugin_abi_version(void) {
  return FORAGE_PLUGIN_ABI_VERSION + 1;
}
extern "C" const char* forage_plugin_name(void) {
  return "future";
}
extern "C" const char* forage_plugin_version(void) {
  return "9.9";
}
extern "C" void forage_plugin_register(forage::PluginRegistrar*) {}
