#include "run/plugin_loader.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <forage/plugin.h>

#include "engine/fitness/fitness_function.h"
#include "engine/sim/food_placement.h"
#include "engine/util/hex.h"
#include "engine/util/text_checks.h"
#include "store/file_identity.h"

namespace forage::run {
namespace {

std::vector<LoadedPlugin>& Loaded() {
  static auto* loaded = new std::vector<LoadedPlugin>();  // plugins stay loaded until exit
  return *loaded;
}

// The file's bytes, hashed; refuses what is not a regular file.
Result<std::string> HashOfFile(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Status::InvalidInput("plugin " + path + ": cannot open it");
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return Status::InvalidInput("plugin " + path + ": " + store::KindOfFile(st.st_mode) +
                                ", not a shared library file");
  }
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0) {
      XXH3_freeState(state);
      close(fd);
      return Status::InvalidInput("plugin " + path + ": cannot read it");
    }
    if (n == 0) break;
    XXH3_128bits_update(state, buffer, static_cast<size_t>(n));
  }
  const XXH128_hash_t h = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  close(fd);
  return Hex64(h.high64) + Hex64(h.low64);
}

// A component as a plugin offered it, not yet registered.
template <typename T>
struct Offered {
  std::string name, description;
  std::shared_ptr<const T> component;
};

// Collects a plugin's components, so that all of them are checked before any is registered.
class Collecting : public PluginRegistrar {
 public:
  void AddFitnessFunction(const std::string& name, const std::string& description,
                          std::shared_ptr<const FitnessFunction> function) override {
    fitness.push_back({name, description, std::move(function)});
  }
  void AddFoodPlacement(const std::string& name, const std::string& description,
                        std::shared_ptr<const FoodPlacement> placement) override {
    placements.push_back({name, description, std::move(placement)});
  }
  std::vector<Offered<FitnessFunction>> fitness;
  std::vector<Offered<FoodPlacement>> placements;
};

// The registry's own rules, on a scratch registry: "" or why the components are refused.
template <typename T>
std::string Refusal(const std::vector<Offered<T>>& offered, const std::string& kind,
                    const std::string& origin) {
  Registry<T> scratch;
  for (const Offered<T>& o : offered) {
    if (o.component == nullptr) return kind + " '" + o.name + "' is null";
    if (Status s =
            scratch.Register({o.name, o.description, origin, false, o.component, "", "", ""});
        !s.ok())
      return s.message();
  }
  return "";
}

// Registers components that passed Refusal; the plugin's name is unique among those loaded,
// so its origin is new to the registry and nothing can be refused here.
template <typename T>
void RegisterOffered(Registry<T>& registry, const std::vector<Offered<T>>& offered,
                     const std::string& kind, const std::string& origin, LoadedPlugin& plugin) {
  for (const Offered<T>& o : offered) {
    Status s = registry.Register({o.name, o.description, origin, false, o.component, plugin.name,
                                  plugin.version, plugin.file_hash});
    (void)s;
    plugin.components.push_back(kind + " " + o.name);
  }
}

template <typename F>
F Symbol(void* handle, const char* name) {
  return reinterpret_cast<F>(dlsym(handle, name));
}

}  // namespace

Result<LoadedPlugin> LoadPlugin(const std::string& path) {
  if (path.empty()) return Status::InvalidInput("--plugin: an empty path");
  const std::string resolved = store::ResolvedPath(path);
  for (const LoadedPlugin& p : Loaded()) {
    if (p.path == resolved) return p;
  }
  Result<std::string> hash = HashOfFile(resolved);
  if (!hash.ok()) return hash.status();
  void* handle = dlopen(resolved.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return Status::InvalidInput("plugin " + path + ": cannot load it: " +
                                EscapeControl(why != nullptr ? why : "unknown error"));
  }
  const auto abi = Symbol<int (*)()>(handle, "forage_plugin_abi_version");
  const auto name_of = Symbol<const char* (*)()>(handle, "forage_plugin_name");
  const auto version_of = Symbol<const char* (*)()>(handle, "forage_plugin_version");
  const auto add = Symbol<void (*)(PluginRegistrar*)>(handle, "forage_plugin_register");
  const auto refuse = [&](const std::string& why) {
    dlclose(handle);
    return Status::InvalidInput("plugin " + path + ": " + why);
  };
  if (abi == nullptr || name_of == nullptr || version_of == nullptr || add == nullptr) {
    return refuse(
        "not a forage plugin (it lacks forage_plugin_abi_version, forage_plugin_name, "
        "forage_plugin_version or forage_plugin_register; see include/forage/plugin.h)");
  }
  if (const int version = abi(); version != FORAGE_PLUGIN_ABI_VERSION) {
    return refuse("built for plugin ABI version " + std::to_string(version) +
                  ", but this forage has ABI version " + std::to_string(FORAGE_PLUGIN_ABI_VERSION) +
                  "; rebuild the plugin against this forage's include/forage/plugin.h");
  }
  LoadedPlugin plugin;
  plugin.name = name_of() != nullptr ? name_of() : "";
  plugin.version = version_of() != nullptr ? version_of() : "";
  plugin.path = resolved;
  plugin.file_hash = *hash;
  if (!IsComponentName(plugin.name)) {
    return refuse("its name '" + EscapeControl(plugin.name) +
                  "' is not 1-40 of a-z, 0-9, '_' and '-', starting with a letter");
  }
  if (plugin.version.empty() || plugin.version.size() > 40 ||
      FirstControlCharacter(plugin.version) != std::string::npos) {
    return refuse("its version '" + EscapeControl(plugin.version) +
                  "' is not one line of at most 40 characters");
  }
  for (const LoadedPlugin& p : Loaded()) {
    if (p.name == plugin.name) {
      return refuse("a plugin named '" + plugin.name + "' is already loaded from " + p.path);
    }
  }
  Collecting collected;
  add(&collected);
  const std::string origin = "plugin " + plugin.name + " " + plugin.version + " (" + resolved + ")";
  for (const std::string& why : {Refusal(collected.fitness, "fitness function", origin),
                                 Refusal(collected.placements, "food placement", origin)}) {
    if (!why.empty()) return refuse(why);
  }
  RegisterOffered(FitnessFunctions(), collected.fitness, "fitness", origin, plugin);
  RegisterOffered(FoodPlacements(), collected.placements, "placement", origin, plugin);
  Loaded().push_back(plugin);  // the handle stays open: its code is registered
  return plugin;
}

const std::vector<LoadedPlugin>& LoadedPlugins() {
  return Loaded();
}

Status LoadRequested(const PluginRequest& request, const std::string& folder) {
  for (const std::string& file : request.load) {
    const std::string path = !file.empty() && file[0] == '/' ? file : folder + "/" + file;
    if (Result<LoadedPlugin> p = LoadPlugin(path); !p.ok()) return p.status();
  }
  if (request.first) {
    FitnessFunctions().PreferPlugins(true);
    FoodPlacements().PreferPlugins(true);
  }
  return Status::Ok();
}

namespace {

// Adds the plugin behind a component (if it is one) to `uses`, one row per plugin.
template <typename T>
void AddUse(const typename Registry<T>::Entry* e, const std::string& kind,
            std::vector<store::PluginUse>& uses) {
  if (e == nullptr || e->builtin) return;
  for (store::PluginUse& u : uses) {
    if (u.name == e->plugin) {
      u.components += ", " + kind + " " + e->name;
      return;
    }
  }
  uses.push_back({e->plugin, e->plugin_version, e->plugin_file_hash, kind + " " + e->name});
}

}  // namespace

std::vector<store::PluginUse> PluginsUsedBy(const ExperimentConfig& config) {
  std::vector<store::PluginUse> uses;
  AddUse<FitnessFunction>(FitnessFunctions().Find(config.evaluation.fitness), "fitness", uses);
  AddUse<FoodPlacement>(FoodPlacements().Find(config.evaluation.placement), "placement", uses);
  return uses;
}

Status RequirePlugins(store::LineageStore& store, int64_t experiment) {
  Result<std::vector<store::PluginUse>> uses = store.ExperimentPlugins(experiment);
  if (!uses.ok()) return uses.status();
  std::string problems;
  for (const store::PluginUse& u : *uses) {
    const LoadedPlugin* loaded = nullptr;
    for (const LoadedPlugin& p : Loaded())
      if (p.name == u.name) loaded = &p;
    const std::string wanted = "plugin '" + u.name + "' " + u.version + " (file hash " +
                               u.file_hash + "; " + u.components + ")";
    if (loaded == nullptr) {
      problems += "\n  " + wanted + " is not loaded: give its file with --plugin FILE.so";
    } else if (loaded->version != u.version || loaded->file_hash != u.file_hash) {
      problems += "\n  " + wanted + " differs from the loaded one: version " + loaded->version +
                  ", file hash " + loaded->file_hash + " (" + loaded->path + ")";
    }
  }
  if (problems.empty()) return Status::Ok();
  return Status::InvalidInput(store.path() + ": experiment " + std::to_string(experiment) +
                              " was evolved with plugins this forage does not have:" + problems);
}

}  // namespace forage::run
