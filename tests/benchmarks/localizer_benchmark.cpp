// Localizer speed (issue 5 targets, this 2-core machine):
//   semantic update, 10,000 particles x 8 detections, 1 thread      <= 0.5 ms
//   beam-end update, 10,000 particles x 100 beams, 1 thread         <= 1.5 ms
//   whole filter step at 10,000 particles, 2 threads                <= 3 ms
//   replay of a 10-minute synthetic log at 10,000 particles         >= 50x real time
//   replay while tracking (from the first pose), 10,000 and 2,000 particles  >= 500x real time
// Usage: localizer_benchmark [--quick]   (--quick: a 1-minute log, fewer repetitions)
//        localizer_benchmark --map DIR [--quick]
// Prints its figures; it is not a test.
//
// --map DIR (issue 27): the paper's code's workload on a real map (a MAPhisto / hsmcl folder,
// e.g. ../shared/data/hsmcl-jmap): 10,000 particles uniform over the free cells, 8 detections of
// the mapped objects nearest a pose, 100 and 1,000 beams of a scan ray-cast at that pose, 1 and
// 2 threads, every SIMD path of the beam-end kernel (targets: beam-end 10k x 100, 1 thread
// <= 0.4 ms; 10k x 1,000, 2 threads <= 2 ms; semantic 10k x 8 <= 0.29 ms).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/localization/parallel_blocks.hpp"
#include "core/map/lidar_obstacles.hpp"
#include "core/map/maphisto.hpp"
#include "core/localization/replay.hpp"
#include "core/log/log_writer.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Timing {
  double median_ms;
  double min_ms;
};

template <typename F>
Timing time_it(int reps, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(ms_since(t0));
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front()};
}

void report(const char* what, const Timing& t, double target_ms) {
  std::printf("%-58s median %7.3f ms  min %7.3f ms  (target <= %.2f ms)\n", what, t.median_ms, t.min_ms, target_ms);
}

ParticleSet spread(const OccupancyGrid& grid, size_t n, uint64_t seed) {
  ParticleSet p;
  Rng rng(seed);
  init_from_sampler(p, n, CellSampler::free_cells(grid), rng);
  return p;
}

void bench_models(const SemanticMap& map, const BearingMasks& vis, const LogHeader& rig, int reps) {
  const OccupancyGrid& grid = map.levels[0].floor_plan.grid;
  ParticleSet particles = spread(grid, 10000, 1);
  // 8 detections of static classes at assorted bearings.
  const char* names[8] = {"door", "desk", "whiteboard", "sink", "oven", "plant", "storage", "door"};
  std::vector<SemanticCue> cues;
  for (int k = 0; k < 8; ++k) cues.push_back({map.class_index(names[k]), -3.0 + 0.75 * k});
  const SemanticModel semantic(vis, grid, {});
  report("semantic update, 10,000 particles x 8 detections, 1 thread", time_it(reps, [&] {
           particles.set_uniform_weights();
           semantic.reweight(particles, 0, particles.size(), cues);
         }),
         0.5);
  // 100 beams of a real-looking merged scan taken from the middle of office A.
  std::vector<LogRecord> one;
  test::simulate_log(map, rig, {{2.0, 4.0, 0.3}}, {}, [&](const LogRecord& r) { one.push_back(r); });
  ScanAssembler assembler(rig);
  BeamEnds ends;
  for (const auto& r : one) {
    if (const auto* s = std::get_if<ScanRecord>(&r)) {
      for (const auto& m : assembler.add(*s)) ends = subsample_beams(m.ends, 100);
    }
  }
  const BeamEndModel beam_end(grid, {});
  report("beam-end update, 10,000 particles x 100 beams, 1 thread", time_it(reps, [&] {
           particles.set_uniform_weights();
           beam_end.reweight(particles, 0, particles.size(), ends);
         }),
         1.5);
}

// One filter step as the log drives it: 0.1 m of odometry (motion noise), a merged scan of
// 2 x 1041 beams (gate passed, 100 beams used), a frame of 8 detections, resampling.
void bench_step(const SemanticMap& map, const BearingMasks& vis, const LogHeader& rig, int reps) {
  LocalizerConfig c;
  c.method = Method::kSmcl;
  c.particles = 10000;
  c.threads = 2;
  c.resampling.min_effective_fraction = 1.0;  // resample at every correction: the worst case
  Localizer loc(map, 0, rig, c, &vis);
  std::vector<Pose2> traj;
  for (int i = 0; i < 400; ++i) traj.push_back({1.0 + 0.0051 * i, 1.0, 0.0});  // corridor, 0.102 m per scan
  std::vector<LogRecord> records;
  test::SimRates rates;
  rates.odom_hz = 100;
  rates.scan_hz = 5;
  rates.camera_hz = 5;
  test::simulate_log(map, rig, traj, rates, [&](const LogRecord& r) { records.push_back(r); });
  // Exactly 8 detections per frame (camera 0, padded with doors), the target's semantic cost.
  for (auto& r : records) {
    if (auto* d = std::get_if<DetectionsRecord>(&r)) {
      if (d->camera != 0) d->objects.clear();
      while (d->camera == 0 && d->objects.size() < 8) d->objects.push_back({"door", 0.9, {300, 0, 340, 1}});
      d->objects.resize(d->camera == 0 ? 8 : 0);
    }
  }
  // Steps = groups of records between two scans.
  std::vector<std::pair<size_t, size_t>> steps;
  size_t begin = 0;
  for (size_t i = 0; i < records.size(); ++i) {
    if (std::holds_alternative<ScanRecord>(records[i]) && std::get<ScanRecord>(records[i]).lidar == 1) {
      steps.emplace_back(begin, i + 1);
      begin = i + 1;
    }
  }
  size_t next = 0;
  for (int warm = 0; warm < 3; ++warm, ++next) {
    for (size_t i = steps[next].first; i < steps[next].second; ++i) loc.process(records[i]);
  }
  const size_t lidar_before = loc.stats().lidar_updates;
  const size_t semantic_before = loc.stats().semantic_updates;
  const Timing t = time_it(std::min<int>(reps, static_cast<int>(steps.size() - next)), [&] {
    for (size_t i = steps[next].first; i < steps[next].second; ++i) loc.process(records[i]);
    ++next;
  });
  report("whole step (predict, lidar, semantic, resample), 10k, 2 thr", t, 3.0);
  std::printf("%-58s %zu lidar and %zu semantic updates in %zu steps\n", "  (check)", loc.stats().lidar_updates - lidar_before,
              loc.stats().semantic_updates - semantic_before, next - 3);
}

void bench_replay(const SemanticMap& map, const BearingMasks& vis, const LogHeader& rig, double minutes) {
  const auto dir = std::filesystem::temp_directory_path() / "floorcue-localizer-benchmark";
  std::filesystem::create_directories(dir);
  const auto log_path = dir / "office.jsonl.gz";
  // A loop through the corridor and all three rooms at 0.5 m/s, repeated.
  const std::vector<Point2> loop = {{1, 1},   {2, 1},   {2, 5},  {3, 6}, {2, 5},  {2, 1},   {6, 1}, {6, 5},
                                    {5, 6},   {6, 5},   {6, 1},  {10, 1}, {10, 5}, {11, 6}, {10, 5}, {10, 1},
                                    {11, 1},  {1, 1}};
  std::vector<Point2> route;
  const auto t0 = Clock::now();
  std::vector<Pose2> traj;
  while (static_cast<double>(traj.size()) < minutes * 60 * 20) {
    route.insert(route.end(), loop.begin(), loop.end());
    traj = test::route_trajectory(route, 0.0, 0.5, 1.0, 20.0);
  }
  traj.resize(static_cast<size_t>(minutes * 60 * 20));
  {
    LogWriter w(log_path, rig);
    test::simulate_log(map, rig, traj, {}, [&](const LogRecord& r) { w.write(r); });
    w.close();
  }
  std::printf("synthetic log: %.0f s, 20 Hz odometry, 2 x 1041-beam lidars at 10 Hz, 4 cameras at 5 Hz, %.1f MB gz "
              "(made in %.1f s)\n",
              minutes * 60, static_cast<double>(std::filesystem::file_size(log_path)) / 1e6, ms_since(t0) / 1000);
  // smcl over the log with `particles`, `threads` and, when tracking, the log's first pose.
  const auto replay = [&](size_t particles, int threads, bool tracking, LocalizerStats& stats) {
    LocalizerConfig c;
    c.method = Method::kSmcl;
    c.particles = particles;
    c.threads = threads;
    if (tracking) c.initial_pose = InitialPose{traj.front(), {0.2, 0.2, 0.1}};
    LogReader reader(log_path);
    Localizer loc(map, 0, reader.header(), c, &vis);
    ReplayOptions ro;
    ro.tum_path = dir / "est.tum";
    const ReplaySummary s = replay_log(reader, loc, ro);
    stats = loc.stats();
    return s;
  };
  for (int threads : {1, 2}) {
    LocalizerStats stats;
    const ReplaySummary s = replay(10000, threads, false, stats);
    std::printf("replay, smcl, 10,000 particles, %d thread(s): %.2f s wall for %.0f s of log = %.1fx real time "
                "(target >= 50x); %zu lidar + %zu semantic updates\n",
                threads, s.wall_s, s.log_duration_s(), s.real_time_factor(), stats.lidar_updates,
                stats.semantic_updates);
  }
  // Tracking (issue 27: >= 500x real time): smcl started around the log's first pose, as
  // `evaluate --track` starts it, at the localizer's default 10,000 particles and at the 2,000
  // the CARMEN tracking runs use, on 2 threads.
  for (size_t particles : {size_t{10000}, size_t{2000}}) {
    LocalizerStats stats;
    const ReplaySummary s = replay(particles, 2, true, stats);
    std::printf("replay while tracking, smcl, %zu particles, 2 threads: %.2f s wall for %.0f s of log = %.1fx real "
                "time (target >= 500x)\n",
                particles, s.wall_s, s.log_duration_s(), s.real_time_factor());
  }
  std::filesystem::remove_all(dir);
}


// Runs fn(begin, end) over the particles in the localizer's fixed blocks on `pool`.
template <typename F>
void over_blocks(ParallelBlocks& pool, size_t n, F&& fn) {
  pool.run(block_count(n), [&](size_t b) { fn(block_begin(b), block_end(b, n)); });
}

void bench_real_map(const std::filesystem::path& dir, int reps) {
  const SemanticMap map = import_maphisto(dir).map;
  const Level& level = map.levels[0];
  const LocalizerConfig config;
  const OccupancyGrid grid = lidar_obstacle_grid(map, level, config.lidar.obstacle_margin_m);
  std::printf("%s: %d x %d cells at %.3f m, %zu objects\n", dir.filename().c_str(), grid.width_px(),
              grid.height_px(), grid.resolution_m_per_px(), level.objects.size());
  // The pose: the free cell deepest inside free space (seeded, so every run takes the same).
  const DistanceField edt = DistanceField::build(level.floor_plan.grid, EdtObstacles::kOccupied);
  Pose2 pose;
  float best = -1.0F;
  for (int row = 0; row < grid.height_px(); ++row) {
    for (int col = 0; col < grid.width_px(); ++col) {
      if (edt.distance_m(col, row) > best && level.floor_plan.grid.value(col, row) == 0) {
        best = edt.distance_m(col, row);
        const Point2 c = grid.cell_center(col, row);
        pose = {c.x(), c.y(), 0.3};
      }
    }
  }
  // A scan ray-cast from it (the YouBot's two lidars merged), and 8 detections of the mapped
  // objects nearest it, at their true bearings.
  const LogHeader rig = test::youbot_rig();
  std::vector<LogRecord> one;
  test::simulate_log(map, rig, {pose}, {}, [&](const LogRecord& r) { one.push_back(r); });
  ScanAssembler assembler(rig);
  BeamEnds merged;
  for (const auto& r : one) {
    if (const auto* sc = std::get_if<ScanRecord>(&r)) {
      for (const auto& m : assembler.add(*sc)) merged = m.ends;
    }
  }
  std::vector<const Object*> objects;
  for (const Object& o : level.objects) objects.push_back(&o);
  std::sort(objects.begin(), objects.end(), [&](const Object* a, const Object* b) {
    return (a->rect.normalized().center() - Point2{pose.x_m, pose.y_m}).norm() <
           (b->rect.normalized().center() - Point2{pose.x_m, pose.y_m}).norm();
  });
  std::vector<SemanticCue> cues;
  for (size_t k = 0; k < std::min<size_t>(8, objects.size()); ++k) {
    const Point2 d = objects[k]->rect.normalized().center() - Point2{pose.x_m, pose.y_m};
    cues.push_back({map.class_index(objects[k]->class_name), wrap_angle(std::atan2(d.y(), d.x()) - pose.yaw_rad)});
  }
  std::printf("pose (%.2f, %.2f) %.1f m from the nearest wall; scan of %zu beam ends; %zu detections\n", pose.x_m,
              pose.y_m, static_cast<double>(best), merged.size(), cues.size());
  ParticleSet particles = spread(level.floor_plan.grid, 10000, 1);
  const BeamEndModel beam_end(grid, config.lidar.beam_end);
  for (const size_t beams : {100UL, 1000UL}) {
    const BeamEnds ends = subsample_beams(merged, beams);
    for (const int threads : {1, 2}) {
      ParallelBlocks pool(threads);
      for (const SimdPath path : available_simd_paths()) {
        char what[96];
        std::snprintf(what, sizeof what, "beam-end, 10k x %zu beams, %d thread(s), %s", ends.size(), threads,
                      to_string(path));
        const double target = beams == 100 && threads == 1 ? 0.4 : beams == 1000 && threads == 2 ? 2.0 : 0.0;
        const Timing t = time_it(reps, [&] {
          particles.set_uniform_weights();
          over_blocks(pool, particles.size(),
                      [&](size_t b, size_t e) { beam_end.reweight(particles, b, e, ends, path); });
        });
        if (target > 0) {
          report(what, t, target);
        } else {
          std::printf("%-58s median %7.3f ms  min %7.3f ms\n", what, t.median_ms, t.min_ms);
        }
      }
    }
  }
  const auto t0 = Clock::now();
  const LocalizerVisibility vis = load_localizer_visibility(
      map, 0, config.semantic, std::filesystem::temp_directory_path() / "floorcue-bench-none.visibility", 2);
  std::printf("visibility for the semantic model: %s in %.2f s\n", vis.from_cache ? "from cache" : "built",
              ms_since(t0) / 1000);
  std::filesystem::remove(std::filesystem::temp_directory_path() / "floorcue-bench-none.visibility");
  const SemanticModel semantic(vis.masks, level.floor_plan.grid, config.semantic.model);
  for (const int threads : {1, 2}) {
    ParallelBlocks pool(threads);
    char what[96];
    std::snprintf(what, sizeof what, "semantic update, 10k x %zu detections, %d thread(s)", cues.size(), threads);
    const Timing t = time_it(reps, [&] {
      particles.set_uniform_weights();
      over_blocks(pool, particles.size(), [&](size_t b, size_t e) { semantic.reweight(particles, b, e, cues); });
    });
    if (threads == 1) {
      report(what, t, 0.29);
    } else {
      std::printf("%-58s median %7.3f ms  min %7.3f ms\n", what, t.median_ms, t.min_ms);
    }
  }
}

}  // namespace
}  // namespace floorcue

int main(int argc, char** argv) {
  using namespace floorcue;
  bool quick = false;
  std::filesystem::path real_map;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--map") == 0 && i + 1 < argc) real_map = argv[++i];
  }
  if (!real_map.empty()) {
    if (!is_maphisto_path(real_map)) {
      std::printf("localizer_benchmark: %s is not a MAPhisto / hsmcl folder; nothing to measure\n",
                  real_map.c_str());
      return 0;
    }
    bench_real_map(real_map, quick ? 20 : 100);
    return 0;
  }
  const SemanticMap map = test::make_office_map(0.05);
  const auto t0 = Clock::now();
  const BearingMasks vis = test::brute_force_visibility(map);
  const LogHeader rig = test::youbot_rig();
  std::printf("synthetic office 12 m x 8 m at 0.05 m/cell (%d x %d cells), visibility by ray marching in %.1f s\n",
              map.levels[0].floor_plan.grid.width_px(), map.levels[0].floor_plan.grid.height_px(), ms_since(t0) / 1000);
  bench_models(map, vis, rig, quick ? 20 : 200);
  bench_step(map, vis, rig, quick ? 20 : 60);
  bench_replay(map, vis, rig, quick ? 1.0 : 10.0);
  return 0;
}
