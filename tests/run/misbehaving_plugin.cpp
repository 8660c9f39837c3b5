// Plugins that misbehave while they register, built once per way (MISBEHAVE = 1, 2, 3): forage
// tests a plugin in a child process first, so none of them may take forage down, and each
// must be refused with a message naming it.
#include <forage/plugin.h>

#include <stdexcept>

FORAGE_PLUGIN_ABI_DEFINITION

extern "C" const char* forage_plugin_name(void) {
  return "misbehaving";
}
extern "C" const char* forage_plugin_version(void) {
  return "0.1";
}
extern "C" void forage_plugin_register(forage::PluginRegistrar* registrar) {
#if MISBEHAVE == 1
  // A crash in the registration: a write through a null pointer (SIGSEGV).
  volatile int* nowhere = nullptr;
  *nowhere = 1;
  (void)registrar;
#elif MISBEHAVE == 2
  // A C++ exception out of the registration.
  (void)registrar;
  throw std::runtime_error("the plugin's own failure");
#elif MISBEHAVE == 3
  // A sensor set with more global sensors than a genome can address.
  class TooMany : public forage::SensorSet {
   public:
    forage::SensorLayout Layout(uint32_t blocks) const override {
      return forage::SensorLayout{blocks, 3, 3};
    }
    std::vector<uint32_t> FoodSlots(const forage::SensorLayout&) const override { return {}; }
    void ClearContacts(const forage::SensorLayout&, std::span<double>) const override {}
    void MarkContact(const forage::SensorLayout&, uint32_t, std::span<double>) const override {}
    void Measure(const forage::Creature&, const forage::Vec2&, const forage::ControllerModel&,
                 std::span<double>) const override {}
  };
  registrar->AddSensorSet("too-many", "three global sensors", std::make_shared<TooMany>());
#endif
}
