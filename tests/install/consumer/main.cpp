// An outside program on an installed floorcue: loads a map, simulates two seconds of the
// robot in it and runs the localizer until its first filter update (one step).
#include <cstdio>
#include <vector>

#include "core/common/error.hpp"
#include "core/localization/localizer.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MAP.floorcue.json\n");
    return 2;
  }
  try {
    const floorcue::SemanticMap map = floorcue::load_semantic_map(argv[1]);
    floorcue::sim::SimulationConfig sim;
    sim.duration_s = 2.0;
    floorcue::LogHeader header;
    std::vector<floorcue::LogRecord> records;
    (void)floorcue::sim::simulate(
        map, sim, [&](const floorcue::LogHeader& h) { header = h; },
        [&](const floorcue::LogRecord& r) { records.push_back(r); });
    floorcue::LocalizerConfig config;
    config.method = floorcue::Method::kMcl;
    config.particles = 500;
    config.threads = 1;
    floorcue::Localizer localizer(map, 0, header, config);
    int updates = 0;
    localizer.on_update = [&](const floorcue::FilterUpdate&) { ++updates; };
    for (const floorcue::LogRecord& r : records) {
      localizer.process(r);
      if (updates > 0) break;
    }
    if (updates == 0) {
      std::fprintf(stderr, "consumer: no localizer update in %zu records\n", records.size());
      return 1;
    }
    const floorcue::Pose2& p = localizer.estimate().pose;
    std::printf("map %s: %zu level(s), %zu rooms; one localizer step: %zu particles, estimate %.2f %.2f\n",
                argv[1], map.levels.size(), map.levels[0].rooms.size(), localizer.particles().size(), p.x_m,
                p.y_m);
    return 0;
  } catch (const floorcue::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
