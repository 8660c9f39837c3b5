// The plugin API: a shared library that `forage --plugin FILE.so` (or a config's
// `[plugins] load = [...]`) loads registers components through it (docs/plugins.md).
//
// A plugin defines the four functions declared at the bottom with C linkage. forage calls
// forage_plugin_abi_version() first and refuses the plugin unless it returns the
// FORAGE_PLUGIN_ABI_VERSION forage itself was built with: the components are C++ objects, so
// a plugin must be built against the same forage headers, by the same compiler and standard
// library. Then forage_plugin_register() adds the plugin's components; each is recorded with
// the plugin's name, version and the hash of its file, and a store evolved with a plugin's
// component will not replay, verify, resume or map without the same plugin.
//
// Installed, this header and the engine headers it includes live under
// PREFIX/include/forage; `pkg-config --cflags forage-plugin` gives the flags a plugin is
// compiled with (docs/plugins.md, which also says how to make a plugin's file hash
// reproducible).
#pragma once

#include <memory>
#include <string>

#include "engine/brain/controller.h"
#include "engine/fitness/fitness_function.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/sensor_set.h"

// Bumped whenever a component interface or this registrar changes (2: sensor sets and
// controllers).
#define FORAGE_PLUGIN_ABI_VERSION 2

namespace forage {

class PluginRegistrar {
 public:
  virtual ~PluginRegistrar() = default;
  // `name`: 1-40 of a-z, 0-9, '_' and '-', starting with a letter (what configs and --fitness
  // say); `description`: one line for `forage plugins`.
  virtual void AddFitnessFunction(const std::string& name, const std::string& description,
                                  std::shared_ptr<const FitnessFunction> function) = 0;
  // A food placement, for `[evaluation] placement = "NAME"`.
  virtual void AddFoodPlacement(const std::string& name, const std::string& description,
                                std::shared_ptr<const FoodPlacement> placement) = 0;
  // A sensor set, for `[evaluation] sensors = "NAME"`: what a creature senses and where each
  // value sits in the vector its controller reads. Its Layout may ask for at most
  // limits::kLocalSensorCount local and limits::kGlobalSensorCount global sensors.
  virtual void AddSensorSet(const std::string& name, const std::string& description,
                            std::shared_ptr<const SensorSet> sensors) = 0;
  // A controller, named by a description's `controller NAME` line and by its genomes: it
  // builds its network from the neurons of the built-in controller `neurons_of` ("sims" or
  // "ctrnn"), so its genomes carry those neuron types and vary as that controller's do, and
  // it says what they compute. At most 32 characters of a name.
  virtual void AddController(const std::string& name, const std::string& description,
                             const std::string& neurons_of,
                             std::shared_ptr<const ControllerFactory> factory) = 0;
};

}  // namespace forage

extern "C" {
int forage_plugin_abi_version(void);
const char* forage_plugin_name(void);     // the same rules as a component name
const char* forage_plugin_version(void);  // free text, one line: "1.0"
void forage_plugin_register(forage::PluginRegistrar* registrar);
}

// Defines forage_plugin_abi_version() with the version these headers declare.
#define FORAGE_PLUGIN_ABI_DEFINITION               \
  extern "C" int forage_plugin_abi_version(void) { \
    return FORAGE_PLUGIN_ABI_VERSION;              \
  }
