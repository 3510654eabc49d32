// Issue 27: the beam-end model's AVX2 and AVX-512 kernels give the same bits as the scalar one,
// so a seed gives the same trajectory on any x86-64.
#include "core/localization/beam_end_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/localization/beam_end_model.hpp"
#include "core/localization/random.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

// Particles over the office and beyond its edges (some beams end off the map, some particles
// stand off it), with headings all round.
ParticleSet scattered_particles(size_t n, uint64_t seed) {
  ParticleSet p;
  p.resize(n);
  Rng rng(seed);
  for (size_t i = 0; i < n; ++i) p.set_pose(i, {rng.uniform(-2.0, 14.0), rng.uniform(-2.0, 10.0), rng.uniform(-4.0, 4.0)});
  return p;
}

BeamEnds fan_of_beams(size_t k, uint64_t seed) {
  BeamEnds ends;
  Rng rng(seed);
  for (size_t j = 0; j < k; ++j) {
    const double a = -2.2 + 4.4 * static_cast<double>(j) / static_cast<double>(std::max<size_t>(1, k - 1));
    const double r = rng.uniform(0.1, 12.0);
    ends.push_back(r * std::cos(a), r * std::sin(a));
  }
  return ends;
}

TEST(BeamEndKernels, EveryPathGivesTheScalarBits) {
  const SemanticMap map = test::make_office_map(0.05);
  const BeamEndModel model(map.levels[0].floor_plan.grid, {});
  const std::vector<SimdPath> paths = available_simd_paths();
  ASSERT_EQ(paths.front(), SimdPath::kScalar);
  // Particle counts and ranges that are not multiples of 8 or 16, so the tails run too.
  for (const size_t beams : {1UL, 7UL, 100UL, 1000UL}) {
    for (const auto& [begin, end] : {std::pair<size_t, size_t>{0, 1037}, {5, 21}, {3, 4}}) {
      ParticleSet reference = scattered_particles(1037, beams);
      const BeamEnds ends = fan_of_beams(beams, 7 * beams);
      model.reweight(reference, begin, end, ends, SimdPath::kScalar);
      for (const SimdPath path : paths) {
        ParticleSet p = scattered_particles(1037, beams);
        model.reweight(p, begin, end, ends, path);
        ASSERT_EQ(std::memcmp(p.weight.data(), reference.weight.data(), p.weight.size() * sizeof(double)), 0)
            << to_string(path) << ", " << beams << " beams, particles [" << begin << ", " << end << ")";
      }
    }
  }
  // The weights are not all alike: particles inside the office score above those off the map.
  ParticleSet p = scattered_particles(1037, 1);
  model.reweight(p, 0, p.size(), fan_of_beams(100, 700), active_simd_path());
  EXPECT_GT(*std::max_element(p.weight.begin(), p.weight.end()), 10.0 * *std::min_element(p.weight.begin(), p.weight.end()));
}

TEST(BeamEndKernels, TheWidestPathThisCpuHasIsTheDefault) {
  if (std::getenv("FLOORCUE_SIMD") != nullptr) GTEST_SKIP() << "FLOORCUE_SIMD chooses the path";
  EXPECT_EQ(active_simd_path(), available_simd_paths().back());
}

}  // namespace
}  // namespace floorcue
