#pragma once

#include <filesystem>
#include <functional>
#include <optional>

#include "core/localization/localizer.hpp"
#include "core/log/log_reader.hpp"

namespace floorcue {

struct ReplayOptions {
  std::optional<std::filesystem::path> tum_path;        // estimate after every correction
  std::optional<std::filesystem::path> particles_path;  // particle snapshots (JSON Lines)
  double particles_every_s = 1.0;                       // log time between snapshots
  // Also (or instead) hands each snapshot to this, e.g. to animate the particles.
  std::function<void(double t_s, const ParticleSet& particles)> on_particles;
  // Called now and then with the fraction of the log read and the log time.
  std::function<void(double fraction, double t_s)> on_progress;
};

struct ReplaySummary {
  double wall_s = 0.0;
  double log_start_s = 0.0;
  double log_end_s = 0.0;
  size_t records = 0;
  size_t estimates_written = 0;
  size_t particle_snapshots = 0;
  [[nodiscard]] double log_duration_s() const { return log_end_s - log_start_s; }
  [[nodiscard]] double real_time_factor() const { return wall_s > 0.0 ? log_duration_s() / wall_s : 0.0; }
};

// Feeds every record of `reader` to `localizer`, writing the estimates as a TUM trajectory
// (one line per correction) and, if asked, particle snapshots: one JSON line
// {"t": T, "particles": [[x, y, yaw, weight], ...]} whenever `particles_every_s` of log
// time passed since the last one (schemas/log-particles.schema.json). Both files are put in
// place atomically at the end; on an error neither is left behind.
ReplaySummary replay_log(LogReader& reader, Localizer& localizer, const ReplayOptions& options);

// One particle snapshot line (no newline).
[[nodiscard]] std::string particles_json_line(double t_s, const ParticleSet& particles);

}  // namespace floorcue
