// hotbed — run-time selection by name (OpenFOAM addToRunTimeSelectionTable, LAMMPS styles).
//
// A Registry<Base> maps a name to a factory. Each implementation registers itself in its own .cpp
// file with HOTBED_REGISTER, so adding one edits no central list. Components are OBJECT libraries
// (cmake/hotbed.cmake), so the linker cannot drop a registration.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lib/core/error.h"

namespace hotbed {

template <class Base>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>()>;

  /// The one registry of this family (a function-local static: no static-init-order problem).
  static Registry& instance() {
    static Registry r;
    return r;
  }

  /// Register a factory; a duplicate name is a programming error.
  bool add(const std::string& name, Factory f) {
    HOTBED_VERIFY(!factories_.count(name), "duplicate registration of '" << name << "'");
    factories_.emplace(name, std::move(f));
    return true;
  }

  /// Accept OTHER as a second spelling of the registered NAME (for example a paper's misspelling
  /// of an author): contains() and create() take it, names() and list it not, and the object
  /// created reports NAME.
  bool add_alias(const std::string& other, const std::string& name) {
    HOTBED_VERIFY(!factories_.count(other) && !aliases_.count(other),
                  "alias '" << other << "' is already a name");
    aliases_.emplace(other, name);
    return true;
  }

  /// The registered name OTHER stands for (itself if it is not an alias).
  const std::string& canonical(const std::string& other) const {
    auto a = aliases_.find(other);
    return a == aliases_.end() ? other : a->second;
  }

  bool contains(const std::string& name) const {
    return factories_.count(canonical(name)) != 0;
  }

  /// Create by name (or alias). An unknown name throws InputError listing every valid name.
  std::unique_ptr<Base> create(const std::string& name) const {
    auto it = factories_.find(canonical(name));
    if (it == factories_.end())
      throw InputError("unknown " + std::string(Base::family()) + " '" + name +
                       "' (allowed: " + names_joined() + ")");
    return it->second();
  }

  /// All registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : factories_) out.push_back(kv.first);
    return out;
  }

  std::string names_joined(const std::string& sep = ", ") const {
    std::string s;
    for (const auto& kv : factories_) s += (s.empty() ? "" : sep) + kv.first;
    return s;
  }

 private:
  Registry() = default;
  std::map<std::string, Factory> factories_;
  std::map<std::string, std::string> aliases_;
};

}  // namespace hotbed

#define HOTBED_CONCAT_INNER_(a, b) a##b
#define HOTBED_CONCAT_(a, b) HOTBED_CONCAT_INNER_(a, b)

/// Register class Impl (default-constructible, derived from Base) under NAME.
#define HOTBED_REGISTER(Base, Impl, NAME)                                         \
  namespace {                                                                     \
  const bool HOTBED_CONCAT_(hotbed_registered_, __LINE__) =                       \
      ::hotbed::Registry<Base>::instance().add(NAME, [] {                         \
        return std::unique_ptr<Base>(new Impl());                                 \
      });                                                                         \
  }

/// Accept OTHER as a second spelling of the registered NAME (Registry::add_alias).
#define HOTBED_REGISTER_ALIAS(Base, OTHER, NAME)                                  \
  namespace {                                                                     \
  const bool HOTBED_CONCAT_(hotbed_alias_, __LINE__) =                            \
      ::hotbed::Registry<Base>::instance().add_alias(OTHER, NAME);                \
  }
