#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/common/pose2.hpp"

namespace floorcue::cli {

// "A,B,C" -> three finite numbers (--initial-pose, --initial-std, --track). Error otherwise.
[[nodiscard]] inline Pose2 parse_triple(const std::string& text, const char* option) {
  std::istringstream in(text);
  double v[3];
  char comma = 0;
  if (!(in >> v[0] >> comma) || comma != ',' || !(in >> v[1] >> comma) || comma != ',' || !(in >> v[2]) ||
      !(in >> std::ws).eof() || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    throw Error(std::string(option) + " expects three numbers A,B,C, not \"" + text + "\"");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace floorcue::cli
