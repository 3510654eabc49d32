#include "core/formats/formats_plugin.hpp"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace floorcue {

namespace {

namespace fs = std::filesystem;

// Set by core/CMakeLists.txt on this file only: where the plugin is installed, relative to the
// installed programs' folder. A relative path, the same for every prefix: an installed binary
// holds no path of the machine it was built on (tests/install/check_install.sh checks).
#ifndef FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR
#define FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR "../lib/floorcue/libfloorcue_formats.so"
#endif

struct Loaded {
  const FormatsPlugin* plugin = nullptr;
  std::string status;
};

std::string octal_mode(mode_t mode) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(mode & 07777));
  return buf;
}

// Why `path` (the plugin, or a folder it is in; `what` says which) could be changed by someone
// other than root and the user running floorcue, or "" when it cannot: the rule of ld.so's
// secure mode, which loads only from folders that others cannot write.
std::string untrusted_because(const fs::path& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return what + " cannot be read";
  const uid_t user = ::geteuid();
  if (st.st_uid != 0 && st.st_uid != user) {
    return what + " is owned by uid " + std::to_string(st.st_uid) +
           ", neither root nor the user running floorcue (uid " + std::to_string(user) + ")";
  }
  const bool group = (st.st_mode & S_IWGRP) != 0;
  const bool others = (st.st_mode & S_IWOTH) != 0;
  if (group || others) {
    const char* by = group && others ? "group and others" : group ? "group" : "others";
    return what + " is writable by " + by + " (mode " + octal_mode(st.st_mode) + ")";
  }
  return "";
}

// The one file this process may load, and what named it.
struct Choice {
  fs::path file;
  std::string named_by;
};

std::optional<Choice> choose(std::string& why_none) {
  if (const char* file = std::getenv("FLOORCUE_FORMATS_PLUGIN"); file != nullptr && *file != '\0')
    return Choice{file, "named by $FLOORCUE_FORMATS_PLUGIN"};
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    why_none = "the program's own folder is unknown (/proc/self/exe: " + ec.message() + ")";
    return std::nullopt;
  }
  return Choice{formats_plugin_beside(program), "beside the program"};
}

// Why the chosen file is not loaded, or "" when it may be: it exists, and neither it nor its
// folder (nor, for a symbolic link, the file it names and that file's folder) can be changed by
// others.
std::string refusal(const fs::path& file) {
  std::error_code ec;
  const fs::path real = fs::canonical(file, ec);
  if (ec || !fs::is_regular_file(real, ec)) return "no such file";
  const bool link = fs::is_symlink(fs::symlink_status(file, ec));
  std::vector<std::pair<fs::path, std::string>> checks{
      {real, link ? "the file it links to, " + real.string() + "," : std::string("it")},
      {real.parent_path(), "its folder " + real.parent_path().string()}};
  const fs::path named_folder = fs::canonical(fs::absolute(file).parent_path(), ec);
  if (!ec && named_folder != real.parent_path())
    checks.emplace_back(named_folder, "its folder " + named_folder.string());
  for (const auto& [path, what] : checks) {
    if (std::string why = untrusted_because(path, what); !why.empty()) return "refused: " + why;
  }
  return "";
}

Loaded load() {
  Loaded out;
  std::string why_none;
  const std::optional<Choice> choice = choose(why_none);
  const auto failed = [&](const std::string& reason) {
    out.status = "the formats plugin " + choice->file.string() + " (" + reason +
                 "); it is loaded from there only, " + choice->named_by +
                 ", never from elsewhere (docs/install.md, \"The formats plugin\")";
    return out;
  };
  if (!choice) {
    out.status = "the formats plugin, but " + why_none;
    return out;
  }
  if (std::string why = refusal(choice->file); !why.empty()) return failed(why);
  // Never closed: the plugin's code is used until the process ends. By its absolute path: a name
  // without a slash would make dlopen search the library path instead of opening the file checked.
  void* handle = dlopen(fs::absolute(choice->file).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return failed(std::string("not loadable: ") + dlerror());
  using Entry = const FormatsPlugin* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, kFormatsPluginEntry));
  if (entry == nullptr)
    return failed(std::string("not a floorcue formats plugin: no ") + kFormatsPluginEntry);
  const FormatsPlugin* plugin = entry();
  if (plugin == nullptr || plugin->abi_version != kFormatsPluginAbi ||
      plugin->size != sizeof(FormatsPlugin)) {
    return failed("from another floorcue version: plugin ABI " +
                  (plugin == nullptr ? std::string("unknown") : std::to_string(plugin->abi_version)) +
                  ", this floorcue's " + std::to_string(kFormatsPluginAbi));
  }
  out.plugin = plugin;
  out.status = choice->file.string();
  return out;
}

const Loaded& loaded() {
  static const Loaded instance = load();
  return instance;
}

}  // namespace

std::filesystem::path formats_plugin_beside(const std::filesystem::path& program) {
  return (program.parent_path() / FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR).lexically_normal();
}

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
