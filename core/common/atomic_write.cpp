#include "core/common/atomic_write.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/common/temp_file.hpp"

namespace floorcue {

namespace {

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  TempFile file(path);
  file.write(content);
  file.commit();
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error("is a folder, expected a file", {path.string()});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open file: " + errno_text(), {path.string()});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("cannot read file", {path.string()});
  return ss.str();
}

}  // namespace floorcue
