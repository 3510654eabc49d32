#include "core/eval/compare_shard.hpp"

#include <algorithm>

#include "core/common/error.hpp"
#include "core/eval/report.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

}  // namespace

std::filesystem::path run_compare_shard(const MapUnderTest& map_a, const MapUnderTest& map_b,
                                        const std::vector<std::filesystem::path>& logs,
                                        const CompareOptions& options, const Shard& shard) {
  if (map_a.map == nullptr || map_b.map == nullptr) throw Error("compare needs two maps");
  EvaluationOptions o = options.evaluation;
  const size_t per_map = logs.size() * o.methods.size() * static_cast<size_t>(std::max(0, o.runs));
  const size_t total = 2 * per_map;
  Json body;
  body["rule"] = {{"min_success_change_pp", options.min_success_change_pp},
                  {"min_ate_change_m", options.min_ate_change_m}};
  o.runs_dir = options.output_dir / "a" / "runs";
  o.run_job = [shard, total](size_t job) { return shard.holds(job, total); };
  body["a"] = evaluation_section(run_evaluation(*map_a.map, map_a.path, logs, o), *map_a.map, o.rooms);
  o.runs_dir = options.output_dir / "b" / "runs";
  o.run_job = [shard, total, per_map](size_t job) { return shard.holds(per_map + job, total); };
  body["b"] = evaluation_section(run_evaluation(*map_b.map, map_b.path, logs, o), *map_b.map, o.rooms);
  return write_partial(partial_document(kComparePartialFormat, shard, body), options.output_dir);
}

Comparison merge_compare_partials(const std::vector<std::filesystem::path>& files, const MapLoader& load_map,
                                  CompareOptions& options) {
  const PartialSet set = read_partials(files, kComparePartialFormat);
  const Json& first = set.docs[0];
  options.min_success_change_pp = first["rule"]["min_success_change_pp"].get<double>();
  options.min_ate_change_m = first["rule"]["min_ate_change_m"].get<double>();
  const size_t per_map = first["a"]["inputs"]["planned_runs"].get<size_t>();
  const size_t total = per_map + first["b"]["inputs"]["planned_runs"].get<size_t>();
  const SemanticMap a_map = load_map(first["a"]["inputs"]["map"].get<std::string>());
  const SemanticMap b_map = load_map(first["b"]["inputs"]["map"].get<std::string>());
  EvaluationResult a = merge_section(set, "a", a_map, 0, total, options.output_dir / "a" / "runs");
  write_evaluation_report(a, a_map, options.output_dir / "a");
  EvaluationResult b = merge_section(set, "b", b_map, per_map, total, options.output_dir / "b" / "runs");
  write_evaluation_report(b, b_map, options.output_dir / "b");
  return compare_results(std::move(a), std::move(b), b_map, options);
}

}  // namespace floorcue
