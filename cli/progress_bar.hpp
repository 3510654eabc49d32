#pragma once

#include <cstdio>
#include <string>

namespace floorcue::cli {

// A one-line progress bar on stderr for long jobs (enable it only when stderr is a terminal).
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  // `fraction` in [0, 1]; `t_s` is shown as the log time reached.
  void show(double fraction, double t_s) {
    if (!enabled_) return;
    const int width = 40;
    const int filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r[%s%s] %3d%%  t = %.1f s", std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), ' ').c_str(),
                 static_cast<int>(fraction * 100), t_s);
    std::fflush(stderr);
  }
  void done() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
};

}  // namespace floorcue::cli
