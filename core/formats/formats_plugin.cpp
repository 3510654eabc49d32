#include "core/formats/formats_plugin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <vector>

namespace floorcue {

namespace {

// Set by core/CMakeLists.txt on this file only.
#ifndef FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR
#define FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR "../lib/floorcue/libfloorcue_formats.so"
#endif
#ifndef FLOORCUE_FORMATS_PLUGIN_BUILD_PATH
#define FLOORCUE_FORMATS_PLUGIN_BUILD_PATH ""
#endif
#ifndef FLOORCUE_FORMATS_PLUGIN_INSTALL_PATH
#define FLOORCUE_FORMATS_PLUGIN_INSTALL_PATH ""
#endif

struct Loaded {
  const FormatsPlugin* plugin = nullptr;
  std::string status;
};

std::vector<std::filesystem::path> candidates() {
  if (const char* file = std::getenv("FLOORCUE_FORMATS_PLUGIN"); file != nullptr && *file != '\0')
    return {file};
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((program.parent_path() / FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR).lexically_normal());
  for (const char* path : {FLOORCUE_FORMATS_PLUGIN_BUILD_PATH, FLOORCUE_FORMATS_PLUGIN_INSTALL_PATH}) {
    if (*path != '\0' && std::find(paths.begin(), paths.end(), path) == paths.end()) paths.emplace_back(path);
  }
  return paths;
}

Loaded load() {
  Loaded out;
  std::string tried;
  for (const std::filesystem::path& path : candidates()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      tried += (tried.empty() ? "" : "; ") + path.string() + " (no such file)";
      continue;
    }
    // Never closed: the plugin's code is used until the process ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += (tried.empty() ? "" : "; ") + path.string() + " (" + dlerror() + ")";
      continue;
    }
    using Entry = const FormatsPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kFormatsPluginEntry));
    const FormatsPlugin* plugin = entry != nullptr ? entry() : nullptr;
    if (plugin == nullptr || plugin->abi_version != kFormatsPluginAbi ||
        plugin->size != sizeof(FormatsPlugin)) {
      tried += (tried.empty() ? "" : "; ") + path.string() + " (from another floorcue version)";
      continue;
    }
    out.plugin = plugin;
    out.status = path.string();
    return out;
  }
  out.status =
      "the formats plugin libfloorcue_formats.so was not found or not loadable; looked at: " + tried +
      " (FLOORCUE_FORMATS_PLUGIN names it when it is elsewhere)";
  return out;
}

const Loaded& loaded() {
  static const Loaded instance = load();
  return instance;
}

}  // namespace

const FormatsPlugin* formats_plugin() { return loaded().plugin; }

std::string formats_plugin_status() { return loaded().status; }

const FormatsPlugin& require_formats_plugin(const std::string& what_for, const SourceLocation& where) {
  const FormatsPlugin* plugin = formats_plugin();
  if (plugin == nullptr) throw Error(what_for + " needs " + formats_plugin_status(), where);
  return *plugin;
}

void throw_if_failed(const FormatsPluginResult& result) {
  if (!result.ok) throw Error(result.message, result.where);
}

}  // namespace floorcue
