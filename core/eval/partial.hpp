#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/eval/runner.hpp"
#include "core/eval/shard.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Partial results: what one shard of a sharded evaluation or comparison writes, and how the
// shards are put back together (schemas/eval-partial.schema.json, docs/evaluation.md "Many
// logs, many machines"). A merge gives the report one unsharded run would have written.

inline constexpr const char* kEvalPartialFormat = "floorcue-eval-partial";
inline constexpr const char* kComparePartialFormat = "floorcue-compare-partial";
inline constexpr int kPartialVersion = 1;

// Loads the map a partial names (the CLI's loader reads native maps and MAPhisto folders).
using MapLoader = std::function<SemanticMap(const std::string& path)>;

// One evaluation's part of a partial result: "inputs" (all the runs depend on: the map's
// content hash, each log's and the rooms file's SHA-256, the parameters, the floorcue build,
// the number of planned runs), the logs' room-classifier notes, and the shard's runs with their
// trajectories (the TUM files' text).
[[nodiscard]] nlohmann::ordered_json evaluation_section(const EvaluationResult& shard_result,
                                                        const SemanticMap& map,
                                                        const std::optional<std::filesystem::path>& rooms);

// A partial result: format, version, shard, fingerprint (SHA-256 of every section's inputs and
// of the other members of `body`, so equal in every shard of one evaluation), then `body`.
[[nodiscard]] nlohmann::ordered_json partial_document(const char* format, const Shard& shard,
                                                      const nlohmann::ordered_json& body);

// Writes `doc` to <dir>/part-K-of-N.json atomically (validated first); returns the path.
std::filesystem::path write_partial(const nlohmann::ordered_json& doc, const std::filesystem::path& dir);

// The partial results given to a merge, checked against each other: each of `format`, read and
// valid, the same N and fingerprint, every shard 1..N exactly once. floorcue::Error naming
// the file, or the missing shards, otherwise: a merge never makes a smaller report.
struct PartialSet {
  int count = 0;                             // N
  std::vector<std::filesystem::path> files;  // files[K-1] is shard K's
  std::vector<nlohmann::ordered_json> docs;  // docs[K-1]
};
[[nodiscard]] PartialSet read_partials(const std::vector<std::filesystem::path>& files,
                                       std::string_view format);

// The whole evaluation of section `name` ("evaluation", "a", "b") from the shards, as
// run_evaluation would have returned it: the trajectories are written to `runs_dir` and every
// run scored again from them and the logs. Its runs are jobs job_offset.. of `total_jobs` in
// the shards' numbering (a comparison numbers MAP_B's runs after MAP_A's). `map` is the map
// the section names. floorcue::Error when the map, a log or the rooms file differs from what
// the shards read, or a shard does not hold exactly its runs.
[[nodiscard]] EvaluationResult merge_section(const PartialSet& set, const std::string& name,
                                             const SemanticMap& map, size_t job_offset, size_t total_jobs,
                                             const std::filesystem::path& runs_dir);

// `floorcue evaluate MAP LOG... --shard K/N -o DIR`: runs shard K's runs (trajectories in
// options.runs_dir) and writes DIR/part-K-of-N.json. Returns the shard's result and the file.
struct ShardRun {
  EvaluationResult result;
  std::filesystem::path partial;
};
[[nodiscard]] ShardRun run_evaluation_shard(const SemanticMap& map, const std::filesystem::path& map_path,
                                            const std::vector<std::filesystem::path>& logs,
                                            EvaluationOptions options, const Shard& shard,
                                            const std::filesystem::path& dir);

// `floorcue evaluate merge PART... -o DIR`: the evaluation put together from its shards; the
// caller writes the report (write_evaluation_report) with the map returned in `map`.
[[nodiscard]] EvaluationResult merge_evaluation_partials(const std::vector<std::filesystem::path>& files,
                                                         const MapLoader& load_map,
                                                         const std::filesystem::path& report_dir,
                                                         SemanticMap& map);

}  // namespace floorcue
