#include "core/eval/shard.hpp"

#include <charconv>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

bool parse_int(std::string_view text, int& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

size_t Shard::first_job(size_t jobs) const {
  return static_cast<size_t>(index - 1) * jobs / static_cast<size_t>(count);
}

size_t Shard::end_job(size_t jobs) const {
  return static_cast<size_t>(index) * jobs / static_cast<size_t>(count);
}

std::string Shard::to_string() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard parse_shard(std::string_view text) {
  const std::string shown(text);
  const size_t slash = text.find('/');
  Shard s;
  if (slash == std::string_view::npos || !parse_int(text.substr(0, slash), s.index) ||
      !parse_int(text.substr(slash + 1), s.count)) {
    throw Error("--shard " + shown + ": expected K/N, e.g. 2/4 (the second of four shards)");
  }
  if (s.count < 1) throw Error("--shard " + shown + ": the number of shards N must be at least 1");
  if (s.index < 1 || s.index > s.count) {
    throw Error("--shard " + shown + ": K must be between 1 and N = " + std::to_string(s.count) +
                " (shards are numbered from 1)");
  }
  return s;
}

std::string partial_file_name(const Shard& shard) {
  return "part-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

}  // namespace floorcue
