// Components by name: every built-in is registered the same way a run-time plugin is
// (docs/plugins.md). A name is resolved by the first origin in the chain that knows it:
// built-ins first, then plugins in load order, unless the user asked for plugins first.
// Registration happens while the process starts (built-ins on first use, plugins as they
// load), before any evaluation; lookups from evaluation threads only read.
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "engine/util/status.h"

namespace forage {

inline constexpr std::string_view kBuiltinOrigin = "built-in";

// Names appear in configs, the store and messages: a-z first, then a-z 0-9 _ -, at most 40.
inline bool IsComponentName(std::string_view name) {
  if (name.empty() || name.size() > 40 || name[0] < 'a' || name[0] > 'z') return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  }
  return true;
}

template <typename T>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    std::string origin;  // kBuiltinOrigin, or "plugin NAME VERSION (FILE)"
    bool builtin = true;
    std::shared_ptr<const T> component;
    // A plugin's component: the plugin that registered it (what a store records).
    std::string plugin, plugin_version, plugin_file_hash;
  };

  // Refuses a name its own origin already registered, or an empty name.
  Status Register(Entry entry) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!IsComponentName(entry.name)) {
      return Status::InvalidInput("component name '" + entry.name +
                                  "' is not 1-40 of a-z, 0-9, '_' and '-', starting with a letter");
    }
    for (const Entry& e : entries_) {
      if (e.name == entry.name && e.origin == entry.origin) {
        return Status::InvalidInput("'" + entry.name + "' is registered twice by " + e.origin);
      }
    }
    entries_.push_back(std::move(entry));
    return Status::Ok();
  }

  // A built-in, whose name is distinct by construction (so nothing can be refused).
  void RegisterBuiltin(std::string name, std::string description,
                       std::shared_ptr<const T> component) {
    Status s = Register({std::move(name), std::move(description), std::string(kBuiltinOrigin), true,
                         std::move(component), "", "", ""});
    (void)s;
  }

  // The component the chain resolves `name` to, or nullptr.
  const T* FindComponent(std::string_view name) const {
    const Entry* e = Find(name);
    return e != nullptr ? e->component.get() : nullptr;
  }

  // The entry the chain resolves `name` to, or nullptr.
  const Entry* Find(std::string_view name) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const Entry* found = nullptr;
    for (const Entry& e : entries_) {
      if (e.name != name) continue;
      if (found == nullptr || Before(e, *found)) found = &e;
    }
    return found;
  }

  // Every entry, in resolution order within each name, names in registration order.
  std::vector<const Entry*> All() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<const Entry*> all;
    for (const Entry& e : entries_) all.push_back(&e);
    return all;
  }

  // Plugins resolve before built-ins of the same name (`[plugins] first = true`).
  void PreferPlugins(bool prefer) {
    std::lock_guard<std::mutex> lock(mutex_);
    prefer_plugins_ = prefer;
  }

  // "a, b or c": the names a user may give, for messages.
  std::string Names() const {
    std::vector<std::string> names;
    for (const Entry* e : All()) {
      bool seen = false;
      for (const std::string& n : names) seen = seen || n == e->name;
      if (!seen) names.push_back(e->name);
    }
    std::string text;
    for (size_t i = 0; i < names.size(); ++i)
      text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return text;
  }

 private:
  // Entries are only ever appended, so earlier registration is earlier in the chain.
  bool Before(const Entry& a, const Entry& b) const {
    if (a.builtin != b.builtin) return prefer_plugins_ ? !a.builtin : a.builtin;
    return false;
  }

  mutable std::mutex mutex_;
  std::deque<Entry> entries_;  // a deque: appending keeps every returned pointer valid
  bool prefer_plugins_ = false;
};

}  // namespace forage
