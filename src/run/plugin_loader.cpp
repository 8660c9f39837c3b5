#include "run/plugin_loader.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include <forage/plugin.h>

#include "engine/fitness/fitness_function.h"
#include "engine/genome/limits.h"
#include "engine/genome/neuron_type.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/sensor_set.h"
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
  void AddSensorSet(const std::string& name, const std::string& description,
                    std::shared_ptr<const SensorSet> set) override {
    sensors.push_back({name, description, std::move(set)});
  }
  void AddController(const std::string& name, const std::string& description,
                     const std::string& neurons_of,
                     std::shared_ptr<const ControllerFactory> factory) override {
    controllers.push_back({name, description, std::move(factory)});
    families.push_back(neurons_of);
  }
  std::vector<Offered<FitnessFunction>> fitness;
  std::vector<Offered<FoodPlacement>> placements;
  std::vector<Offered<SensorSet>> sensors;
  std::vector<Offered<ControllerFactory>> controllers;
  std::vector<std::string> families;  // each controller's neurons_of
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

// A name another loaded plugin already registered: which of the two a config means would
// depend on load order (a plugin may still shadow a built-in, docs/plugins.md).
template <typename T>
std::string Clash(const Registry<T>& registry, const std::vector<Offered<T>>& offered,
                  const std::string& kind) {
  for (const Offered<T>& o : offered) {
    for (const typename Registry<T>::Entry* e : registry.All()) {
      if (!e->builtin && e->name == o.name)
        return kind + " '" + o.name + "' is already registered by " + e->origin;
    }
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

// A controller the genome layer would refuse (CheckControllerName): checked before anything
// of the plugin is registered.
std::string ControllerFamilies(const Collecting& c) {
  for (size_t i = 0; i < c.controllers.size(); ++i) {
    if (Status s = CheckControllerName(c.controllers[i].name, c.families[i]); !s.ok())
      return s.message();
  }
  return "";
}

// A sensor set whose layout the genome could not address: more local or global sensors than
// limits:: allows (checked for a body of one and of the most blocks).
std::string SensorLimits(const std::vector<Offered<SensorSet>>& offered) {
  for (const Offered<SensorSet>& o : offered) {
    if (o.component == nullptr) continue;  // Refusal names it
    for (uint32_t blocks : {1u, limits::kMaxBlockCap}) {
      const SensorLayout layout = o.component->Layout(blocks);
      if (layout.blocks != blocks || layout.local_count > limits::kLocalSensorCount ||
          layout.global_count > limits::kGlobalSensorCount) {
        return "sensor set '" + o.name + "' lays out " + std::to_string(layout.local_count) +
               " local and " + std::to_string(layout.global_count) + " global sensor(s) for " +
               std::to_string(blocks) + " block(s) (at most " +
               std::to_string(limits::kLocalSensorCount) + " and " +
               std::to_string(limits::kGlobalSensorCount) + ", for exactly that many blocks)";
      }
    }
  }
  return "";
}

template <typename F>
F Symbol(void* handle, const char* name) {
  return reinterpret_cast<F>(dlsym(handle, name));
}

// What a plugin offers once loaded: its identity and its components, checked but not yet
// registered. `handle` stays open when it succeeds.
struct Opened {
  void* handle = nullptr;
  LoadedPlugin plugin;
  Collecting collected;
};

// dlopen, the entry points, the ABI, the name and version, the registration and its rules:
// every step that runs the plugin's code. Ok, or why the plugin is refused (without the
// "plugin PATH: " prefix).
Status OpenAndCollect(const std::string& resolved, const std::string& hash, Opened& out) {
  void* handle = dlopen(resolved.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return Status::InvalidInput("cannot load it: " +
                                EscapeControl(why != nullptr ? why : "unknown error"));
  }
  const auto refuse = [&](const std::string& why) {
    dlclose(handle);
    return Status::InvalidInput(why);
  };
  const auto abi = Symbol<int (*)()>(handle, "forage_plugin_abi_version");
  const auto name_of = Symbol<const char* (*)()>(handle, "forage_plugin_name");
  const auto version_of = Symbol<const char* (*)()>(handle, "forage_plugin_version");
  const auto add = Symbol<void (*)(PluginRegistrar*)>(handle, "forage_plugin_register");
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
  LoadedPlugin& plugin = out.plugin;
  plugin.name = name_of() != nullptr ? name_of() : "";
  plugin.version = version_of() != nullptr ? version_of() : "";
  plugin.path = resolved;
  plugin.file_hash = hash;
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
  try {
    add(&out.collected);
  } catch (const std::exception& e) {
    return refuse("its registration threw an exception: " + EscapeControl(e.what()));
  } catch (...) {
    return refuse("its registration threw an exception that is not a std::exception");
  }
  const std::string origin = "plugin " + plugin.name + " " + plugin.version + " (" + resolved + ")";
  for (const std::string& why :
       {Refusal(out.collected.fitness, "fitness function", origin),
        Refusal(out.collected.placements, "food placement", origin),
        Refusal(out.collected.sensors, "sensor set", origin),
        Refusal(out.collected.controllers, "controller", origin), ControllerFamilies(out.collected),
        SensorLimits(out.collected.sensors),
        Clash(FitnessFunctions(), out.collected.fitness, "fitness function"),
        Clash(FoodPlacements(), out.collected.placements, "food placement"),
        Clash(SensorSets(), out.collected.sensors, "sensor set"),
        Clash(Controllers(), out.collected.controllers, "controller")}) {
    if (!why.empty()) return refuse(why);
  }
  out.handle = handle;
  return Status::Ok();
}

constexpr int kProbeSeconds = 60;

// Runs OpenAndCollect in a child process first, so that a plugin which crashes while it loads
// (a truncated file's SIGBUS, a bad registration's SIGSEGV, an exception's std::terminate) or
// never returns takes down the child, not forage. The child reports "ok" or why it refused.
Status ProbeInChild(const std::string& resolved, const std::string& hash) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Status::Internal("cannot make a pipe to test the plugin");
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    return Status::Internal("cannot start a process to test the plugin");
  }
  if (child == 0) {
    close(fds[0]);
    // A fault ends the child by its signal, whatever handler the parent had (a sanitizer's
    // would report it and exit), so that the parent can name what happened.
    for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
    Opened opened;
    const Status s = OpenAndCollect(resolved, hash, opened);
    const std::string report = s.ok() ? std::string("ok") : "refused " + s.message();
    size_t written = 0;
    while (written < report.size()) {
      const ssize_t n = write(fds[1], report.data() + written, report.size() - written);
      if (n <= 0) break;
      written += static_cast<size_t>(n);
    }
    _exit(0);  // no atexit handlers or destructors of the plugin's or forage's
  }
  close(fds[1]);
  std::string report;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kProbeSeconds);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (report.size() < 65536) report.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);
  if (timed_out) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    return Status::InvalidInput("did not finish loading within " + std::to_string(kProbeSeconds) +
                                " s (tested in a child process, which was stopped)");
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return Status::InvalidInput(
        "crashed while it loaded (" +
        (abbrev != nullptr ? "SIG" + std::string(abbrev) : "signal " + std::to_string(sig)) +
        (sig == SIGABRT ? ", as an uncaught exception or a failed assertion ends" : "") +
        (sig == SIGBUS ? ", as a truncated or damaged file does" : "") +
        "); forage tested it in a child process and did not load it");
  }
  if (report == "ok") return Status::Ok();
  if (report.rfind("refused ", 0) == 0) return Status::InvalidInput(report.substr(8));
  return Status::InvalidInput("ended (exit status " +
                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                              ") while it loaded, without reporting; it was not loaded");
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
  if (Status s = ProbeInChild(resolved, *hash); !s.ok())
    return Status::InvalidInput("plugin " + path + ": " + s.message());
  Opened opened;
  if (Status s = OpenAndCollect(resolved, *hash, opened); !s.ok())
    return Status::InvalidInput("plugin " + path + ": " + s.message());
  LoadedPlugin& plugin = opened.plugin;
  const std::string origin = "plugin " + plugin.name + " " + plugin.version + " (" + resolved + ")";
  RegisterOffered(FitnessFunctions(), opened.collected.fitness, "fitness", origin, plugin);
  RegisterOffered(FoodPlacements(), opened.collected.placements, "placement", origin, plugin);
  RegisterOffered(SensorSets(), opened.collected.sensors, "sensors", origin, plugin);
  // A controller's name is known to genomes and descriptions with its neurons' family, and its
  // factory to the brain; ControllerFamilies checked both will be accepted.
  for (size_t i = 0; i < opened.collected.controllers.size(); ++i) {
    Status s =
        AddControllerName(opened.collected.controllers[i].name, opened.collected.families[i]);
    (void)s;
  }
  RegisterOffered(Controllers(), opened.collected.controllers, "controller", origin, plugin);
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
    SensorSets().PreferPlugins(true);
    Controllers().PreferPlugins(true);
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

std::vector<store::PluginUse> PluginsUsedBy(const ExperimentConfig& config,
                                            std::string_view controller) {
  std::vector<store::PluginUse> uses;
  AddUse<FitnessFunction>(FitnessFunctions().Find(config.evaluation.fitness), "fitness", uses);
  AddUse<FoodPlacement>(FoodPlacements().Find(config.evaluation.placement), "placement", uses);
  AddUse<SensorSet>(SensorSets().Find(config.evaluation.sensors), "sensors", uses);
  AddUse<ControllerFactory>(Controllers().Find(controller), "controller", uses);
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
