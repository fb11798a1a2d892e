#include "rtplan/framework/plugin_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>
#include <utility>

#include <dlfcn.h>
#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/plugin.hpp"

namespace rtplan {
namespace {

namespace fs = std::filesystem;

/// dlerror() and a plugin's exception text are not ours: keep the error to one line.
std::string oneLine(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw ConfigError(oneLine(fmt::format("plugin '{}': {}", path, problem)));
}

/// Before the registration function is called, none of the plugin's code has run but its
/// static initialisers, and a rejected library can be closed again.
[[noreturn]] void closeAndFail(void* handle, const std::string& path, const std::string& problem) {
  dlclose(handle);
  fail(path, problem);
}

/// A plugin name becomes the records' planner_origin: keep it a plain word.
bool isPluginName(const std::string& name) {
  return !name.empty() && name != "builtin" && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
  });
}

template <typename Entry>
std::vector<Entry> entriesOf(const Registry<Entry>& registry) {
  std::vector<Entry> entries;
  for (const std::string& name : registry.names()) {
    entries.push_back(registry.get(name));
  }
  return entries;
}

/// Sets the loader's provenance on every entry and checks that none of the names is taken.
template <typename Entry>
void stamp(std::vector<Entry>& entries, const Registry<Entry>& host, std::string_view kind,
           const Provenance& provenance, const std::string& path) {
  for (Entry& entry : entries) {
    if (host.contains(entry.name)) {
      fail(path, fmt::format("{} {}: {} '{}' is already registered by {}", provenance.origin,
                             provenance.version, kind, entry.name,
                             host.get(entry.name).provenance.origin));
    }
    entry.provenance = provenance;
  }
}

/// The library a symbol was found in: dlsym also searches the library's dependencies.
bool definedIn(const void* symbol, const std::string& library) {
  Dl_info where{};
  if (dladdr(symbol, &where) == 0 || where.dli_fname == nullptr) {
    return true;  // cannot tell; the ABI check below still applies
  }
  std::error_code ec;
  return fs::equivalent(where.dli_fname, library, ec);
}

}  // namespace

LoadedPlugin PluginLoader::load(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    fail(path, "no such file");
  }
  if (fs::is_directory(path, ec)) {
    fail(path, "is a directory, not a plugin library");
  }
  const std::string library = fs::canonical(path, ec).string();
  for (const LoadedPlugin& loaded : plugins_) {
    if (loaded.library == library) {
      return loaded;  // e.g. named by --plugin and by the suite
    }
  }

  // RTLD_NOW: an unresolved symbol fails here, by name, not at the first call. An absolute
  // path, so that dlopen never searches LD_LIBRARY_PATH for it.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    fail(path, fmt::format("cannot load the library: {}", error != nullptr ? error : "?"));
  }
  dlerror();
  const void* symbol = dlsym(handle, RTPLAN_PLUGIN_SYMBOL_NAME);
  if (symbol == nullptr || !definedIn(symbol, library)) {
    closeAndFail(handle, path,
                 "not an rtplan plugin: it does not define the symbol '" RTPLAN_PLUGIN_SYMBOL_NAME
                 "' (RTPLAN_PLUGIN in rtplan/framework/plugin.hpp)");
  }
  const auto* info = static_cast<const PluginInfo*>(symbol);
  // The ABI number is the only member that every ABI shares: nothing else is read before it
  // matches.
  if (info->abiVersion != kPluginAbiVersion) {
    closeAndFail(
        handle, path,
        fmt::format(
            "plugin ABI version {}, but rtplan {} loads ABI version {} only; rebuild the plugin "
            "against this rtplan",
            info->abiVersion, RTPLAN_VERSION_STRING, kPluginAbiVersion));
  }
  if (info->name == nullptr || info->version == nullptr || info->rtplanVersion == nullptr ||
      info->registerPlugin == nullptr) {
    closeAndFail(handle, path,
                 "malformed rtplan_plugin_info: a member is null (define it with RTPLAN_PLUGIN)");
  }
  LoadedPlugin plugin{info->name, info->version, info->rtplanVersion, library, {}, {}};
  if (!isPluginName(plugin.name)) {
    closeAndFail(handle, path,
                 fmt::format("the plugin name '{}' is not a name (letters, digits, '_', '-', '.'; "
                             "not 'builtin')",
                             plugin.name));
  }
  for (const LoadedPlugin& loaded : plugins_) {
    if (loaded.name == plugin.name) {
      closeAndFail(handle, path,
                   fmt::format("a plugin named '{}' is already loaded, from '{}'", plugin.name,
                               loaded.library));
    }
  }

  // Registered into a set of its own first, so that a failure leaves the host's registries
  // untouched and the loader, not the plugin, decides the provenance.
  Registries staged;
  try {
    info->registerPlugin(staged);
  } catch (const std::exception& e) {
    fail(path,
         fmt::format("{} {}: registration failed: {}", plugin.name, plugin.version, e.what()));
  } catch (...) {
    fail(path, fmt::format("{} {}: registration threw a non-standard exception", plugin.name,
                           plugin.version));
  }
  const Provenance provenance{plugin.name, plugin.version, library};
  std::vector<PlannerEntry> planners = entriesOf(staged.planners);
  std::vector<EnvironmentEntry> environments = entriesOf(staged.environments);
  stamp(planners, registries_.planners, "planner", provenance, path);
  stamp(environments, registries_.environments, "scenario", provenance, path);
  for (PlannerEntry& entry : planners) {
    plugin.planners.push_back(entry.name);
    registries_.planners.add(std::move(entry));
  }
  for (EnvironmentEntry& entry : environments) {
    plugin.scenarios.push_back(entry.name);
    registries_.environments.add(std::move(entry));
  }
  plugins_.push_back(plugin);
  return plugin;
}

void PluginLoader::loadSearchPath(std::string_view searchPath) {
  std::size_t begin = 0;
  while (begin <= searchPath.size()) {
    const std::size_t end = std::min(searchPath.find(':', begin), searchPath.size());
    const std::string entry(searchPath.substr(begin, end - begin));
    begin = end + 1;
    std::error_code ec;
    if (entry.empty()) {
      continue;
    }
    if (!fs::is_directory(entry, ec)) {
      load(entry);
      continue;
    }
    std::vector<std::string> libraries;
    for (const fs::directory_entry& file : fs::directory_iterator(entry, ec)) {
      if (file.path().extension() == ".so" && !file.is_directory(ec)) {
        libraries.push_back(file.path().string());
      }
    }
    if (ec) {
      fail(entry, fmt::format("cannot list the directory: {}", ec.message()));
    }
    std::sort(libraries.begin(), libraries.end());
    for (const std::string& library : libraries) {
      load(library);
    }
  }
}

}  // namespace rtplan
