#pragma once

#include <filesystem>
#include <vector>

#include "core/eval/compare.hpp"
#include "core/eval/partial.hpp"
#include "core/eval/shard.hpp"

namespace floorcue {

// A sharded comparison (docs/evaluation.md "Many logs, many machines"). Its jobs are MAP_A's J
// runs then MAP_B's J runs (each in report order), 2J in all, cut as Shard says.

// `floorcue compare MAP_A MAP_B --logs LOG... --shard K/N -o DIR`: runs shard K's runs, the
// trajectories into DIR/a/runs and DIR/b/runs, and writes DIR/part-K-of-N.json
// (options.output_dir is DIR). Returns that file.
std::filesystem::path run_compare_shard(const MapUnderTest& map_a, const MapUnderTest& map_b,
                                        const std::vector<std::filesystem::path>& logs,
                                        const CompareOptions& options, const Shard& shard);

// `floorcue compare merge PART... -o DIR`: both evaluations put together from the shards, their
// reports written into DIR/a and DIR/b, compared with the thresholds the shards were given (set
// in `options`, whose output_dir is DIR). The caller writes compare.json and compare.md.
[[nodiscard]] Comparison merge_compare_partials(const std::vector<std::filesystem::path>& files,
                                                const MapLoader& load_map, CompareOptions& options);

}  // namespace floorcue
