#include "core/localization/replay.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>

#include "core/log/atomic_stream.hpp"
#include "core/log/tum_trajectory.hpp"

namespace floorcue {

namespace {

void append_number(std::string& out, double v, int decimals) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
  // Trim trailing zeros so that "1.500000" is "1.5" and "2.000000" is "2".
  const char* begin = buf.data();
  const char* end = r.ptr;
  const char* dot = std::find(begin, end, '.');
  if (dot != end) {
    while (end > dot + 1 && *(end - 1) == '0') --end;
    if (end == dot + 1) end = dot;
  }
  out.append(begin, end);
}

}  // namespace

std::string particles_json_line(double t_s, const ParticleSet& particles) {
  std::string out = "{\"t\":";
  append_number(out, t_s, 9);
  out += ",\"particles\":[";
  for (size_t i = 0; i < particles.size(); ++i) {
    if (i > 0) out += ',';
    out += '[';
    append_number(out, particles.x_m[i], 4);
    out += ',';
    append_number(out, particles.y_m[i], 4);
    out += ',';
    append_number(out, particles.yaw_rad[i], 4);
    out += ',';
    out += std::to_string(particles.weight[i]);  // may be tiny: not fixed-point
    out += ']';
  }
  out += "]}";
  return out;
}

ReplaySummary replay_log(LogReader& reader, Localizer& localizer, const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReplaySummary summary;
  std::optional<TumWriter> tum;
  if (options.tum_path) tum.emplace(*options.tum_path);
  std::optional<AtomicStream> particles;
  if (options.particles_path)
    particles.emplace(*options.particles_path, options.particles_path->extension() == ".gz");
  std::optional<double> last_snapshot_s;

  localizer.on_update = [&](const FilterUpdate& u) {
    if (tum) {
      tum->write(u.t_s, localizer.estimate().pose);
      ++summary.estimates_written;
    }
    const bool snapshots = particles || options.on_particles;
    if (snapshots && (!last_snapshot_s || u.t_s - *last_snapshot_s >= options.particles_every_s)) {
      if (particles) particles->write(particles_json_line(u.t_s, localizer.particles()) + "\n");
      if (options.on_particles) options.on_particles(u.t_s, localizer.particles());
      last_snapshot_s = u.t_s;
      ++summary.particle_snapshots;
    }
  };
  bool first = true;
  auto last_progress = start;
  while (std::optional<LogRecord> record = reader.next()) {
    const double t_s = record_time_s(*record);
    if (first) summary.log_start_s = t_s;
    first = false;
    summary.log_end_s = t_s;
    ++summary.records;
    localizer.process(*record);
    if (options.on_progress && (summary.records & 63U) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(200)) {
        options.on_progress(reader.progress(), t_s);
        last_progress = now;
      }
    }
  }
  localizer.finish();
  localizer.on_update = nullptr;
  if (options.on_progress) options.on_progress(1.0, summary.log_end_s);
  if (tum) tum->close();
  if (particles) particles->commit();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace floorcue
