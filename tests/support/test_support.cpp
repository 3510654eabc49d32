#include "tests/support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <vector>

namespace floorcue::test {

std::filesystem::path source_dir() { return FLOORCUE_SOURCE_DIR; }
std::filesystem::path test_data_dir() { return FLOORCUE_TEST_DATA_DIR; }
std::filesystem::path shared_data_dir() { return FLOORCUE_SHARED_DATA_DIR; }
bool has_shared_data(const std::string& sub) {
  return std::filesystem::is_directory(shared_data_dir() / sub);
}
std::filesystem::path cli_binary() { return FLOORCUE_CLI_BINARY; }

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("floorcue-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
           std::to_string(rd() % 100000));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string shell_quote(const std::filesystem::path& p) {
  std::string out = "'";
  for (const char c : p.string()) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

CommandResult run_floorcue(const std::string& args) {
  TempDir tmp;
  const auto out = tmp / "stdout";
  const auto err = tmp / "stderr";
  const std::string cmd = shell_quote(cli_binary()) + " " + args + " >" + shell_quote(out) + " 2>" +
                          shell_quote(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

const std::string& python_with_module(const std::string& module) {
  static std::map<std::string, std::string> found;
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  if (const auto it = found.find(module); it != found.end()) return it->second;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("FLOORCUE_PYTHON")) candidates.emplace_back(env);
  candidates.emplace_back("/usr/bin/python3");  // Debian's, with the python3-* packages; starts fast
  candidates.emplace_back("python3");
  for (const std::string& c : candidates) {
    const std::string cmd = shell_quote(c) + " -c " + shell_quote("import " + module) + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return found[module] = c;
  }
  return found[module] = "";
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace floorcue::test
