#pragma once

#include <zlib.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tests/support/test_support.hpp"

namespace floorcue::test {

// Seeded text that looks like a log or a map: lines of words and numbers (compressible, but
// not trivially so).
inline std::string sample_content(size_t bytes, unsigned seed) {
  std::mt19937 gen(seed);
  std::string out;
  while (out.size() < bytes) {
    out += "{\"t\":" + std::to_string(gen() % 100000) + ",\"room\":\"r" + std::to_string(gen() % 9) + "\"}\n";
  }
  out.resize(bytes);
  return out;
}

// Names in `folder` other than `keep`: temporaries a write left behind.
inline std::vector<std::string> other_files(const std::filesystem::path& folder, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  }
  return out;
}

// The whole file, gunzipped when it is gzip (zlib reads plain files as they are).
inline std::string read_maybe_gzip(const std::filesystem::path& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return "<cannot open>";
  std::string out;
  std::vector<char> buf(4096);
  int n = 0;
  while ((n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()))) > 0)
    out.append(buf.data(), static_cast<size_t>(n));
  gzclose(f);
  return n < 0 ? "<read error>" : out;
}

}  // namespace floorcue::test
