// Loading plugins (include/forage/plugin.h) with dlopen, and the rule that a store evolved
// with a plugin's component only replays, verifies, resumes or maps with that same plugin
// (docs/plugins.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/evolve/experiment_config.h"
#include "engine/util/status.h"
#include "store/lineage_store.h"

namespace forage::run {

struct LoadedPlugin {
  std::string name, version;
  std::string path;                     // as resolved (symbolic links followed)
  std::string file_hash;                // XXH3-128 of the file's bytes
  std::vector<std::string> components;  // "fitness displacement", ...
};

// Loads the plugin at `path` and registers its components. Refuses, naming the file: what is
// not a regular file, what dlopen cannot load, a plugin without the four entry points, one
// built for another plugin ABI, a bad name, or a component name the plugin registers twice.
// Loading the same file twice is a no-op.
Result<LoadedPlugin> LoadPlugin(const std::string& path);

// Every plugin loaded so far, in load order.
const std::vector<LoadedPlugin>& LoadedPlugins();

// Loads a config's `[plugins]` request (ParsePluginRequest), its files resolved against
// `folder`.
Status LoadRequested(const PluginRequest& request, const std::string& folder);

// The plugins whose components `config` and its description's `controller` use, as the store
// records them.
std::vector<store::PluginUse> PluginsUsedBy(const ExperimentConfig& config,
                                            std::string_view controller);

// Ok when every plugin the store recorded for `experiment` is loaded (same name, version and
// file hash); otherwise a message naming each missing or different plugin.
Status RequirePlugins(store::LineageStore& store, int64_t experiment);

}  // namespace forage::run
