#pragma once

#include <filesystem>
#include <string>

namespace floorcue {

// A private folder <temp>/<prefix>-XXXXXX for intermediate files (trajectories of tracking
// runs, parts of logs), removed with everything in it when the object goes. floorcue::Error
// when it cannot be created.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace floorcue
