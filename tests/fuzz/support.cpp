#include "tests/fuzz/support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace floorcue::fuzz {

namespace {

struct WorkDir {
  std::filesystem::path path;
  WorkDir() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern =
        std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/floorcue-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("floorcue fuzz: mkdtemp");
      std::abort();
    }
    path = pattern;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

const std::filesystem::path& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = work_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) property_failed("cannot write the fuzz input file " + path.string());
  return path;
}

void property_failed(const std::string& what) {
  std::fprintf(stderr, "floorcue fuzz: property failed: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

std::filesystem::path source_dir() { return FLOORCUE_SOURCE_DIR; }

void write_seeds_if_asked(const std::vector<std::string>& seeds) {
  const char* dir = std::getenv("FLOORCUE_FUZZ_WRITE_SEEDS");
  if (dir == nullptr || *dir == '\0') return;
  std::filesystem::create_directories(dir);
  for (size_t i = 0; i < seeds.size(); ++i) {
    std::ofstream out(std::filesystem::path(dir) / ("synthetic-" + std::to_string(i)), std::ios::binary);
    out.write(seeds[i].data(), static_cast<std::streamsize>(seeds[i].size()));
  }
  std::exit(0);
}

}  // namespace floorcue::fuzz
