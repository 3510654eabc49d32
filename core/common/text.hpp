#pragma once

#include <string>
#include <string_view>

namespace floorcue {

// "1 piece", "2 pieces", "0 holes": a count and a noun that takes a plain -s.
[[nodiscard]] inline std::string plural(int n, std::string_view noun) {
  std::string out = std::to_string(n) + " ";
  out += noun;
  if (n != 1) out += 's';
  return out;
}

}  // namespace floorcue
