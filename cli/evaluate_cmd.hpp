#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/eval/runner.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::cli {

// Shared by `floorcue evaluate MAP LOG...` and `floorcue compare` (cli/compare_cmd.cpp).

struct EvaluationFlags {
  std::string methods = "mcl,hmcl,smcl,hsmcl";
  int runs = 5;
  size_t particles = 0;
  uint64_t seed = 0;
  int threads = 0;
  std::string config;
  std::string rooms;
  std::string level;
  bool quiet = false;
  std::string track;  // --track SX,SY,SYAW
  CLI::Option* track_opt = nullptr;
  CLI::Option* particles_opt = nullptr;  // given: overrides the config file
  CLI::Option* seed_opt = nullptr;
};

// --methods, --runs, --particles, --seed (unless !with_seed), --threads, --config, --rooms,
// --level, -q. `floorcue compare` leaves --seed to the simulator's --simulate N --seed K.
void add_evaluation_flags(CLI::App& sub, EvaluationFlags& flags, bool with_seed = true);

// The runner's options from the flags, with a progress counter and notes on stderr (unless
// quiet). `runs_dir` receives the trajectories; the level is looked up in `map`.
[[nodiscard]] EvaluationOptions evaluation_options(const EvaluationFlags& flags, const SemanticMap& map,
                                                   const std::filesystem::path& runs_dir);

}  // namespace floorcue::cli
