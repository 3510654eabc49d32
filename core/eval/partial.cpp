#include "core/eval/partial.hpp"

#include <algorithm>
#include <cstdio>

#include "core/cad/sha256.hpp"
#include "core/common/atomic_write.hpp"
#include "core/common/build_info.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/eval/report.hpp"
#include "core/map/native_format.hpp"
#include "core/visibility/content_hash.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr const char* kSchema = "eval-partial.schema.json";
constexpr const char* kSections[] = {"evaluation", "a", "b"};

Error file_error(const fs::path& file, const std::string& message) { return Error(message, {file.string()}); }

std::string build_text() {
  return "floorcue " + std::string(detail::kBuildVersion) + " " + std::string(detail::kBuildCommit);
}

// The map as the localizer sees it: the model in canonical form and each level's cells.
std::string map_content_hash(const SemanticMap& map) {
  ContentHasher h;
  h.add_string(to_canonical_text(map));
  for (const Level& l : map.levels) h.add_u64(grid_content_hash(l.floor_plan.grid));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h.value()));
  return buf;
}

Json file_json(const fs::path& path) {
  return {{"path", path.generic_string()}, {"sha256", sha256_file(path)}};
}

// What the fingerprint covers: the body with each section reduced to its inputs.
std::string fingerprint_of(const std::string& format, const Json& body) {
  Json covered = body;
  for (const char* name : kSections) {
    if (covered.contains(name)) covered[name] = Json{{"inputs", body[name]["inputs"]}};
  }
  return sha256_hex(dump_canonical(Json{{"format", format}, {"body", covered}}));
}

Json body_of(const Json& doc) {
  Json body = doc;
  for (const char* key : {"format", "version", "shard", "fingerprint"}) body.erase(key);
  return body;
}

// Why two partials are not shards of one evaluation, in words.
std::string difference(const Json& a, const Json& b, const std::string& other) {
  for (const char* name : kSections) {
    if (!a.contains(name) || !b.contains(name)) continue;
    const Json& ia = a[name]["inputs"];
    const Json& ib = b[name]["inputs"];
    const std::string where =
        std::string(name) == "evaluation" ? "" : std::string(" of MAP_") + (name[0] == 'a' ? "A" : "B");
    if (ia["floorcue"] != ib["floorcue"]) {
      return "made by " + ib["floorcue"].get<std::string>() + ", " + other + " by " +
             ia["floorcue"].get<std::string>();
    }
    for (size_t i = 0; i < std::min(ia["logs"].size(), ib["logs"].size()); ++i) {
      if (ia["logs"][i] != ib["logs"][i]) {
        return "its log " + std::to_string(i + 1) + where + " is " +
               ib["logs"][i]["path"].get<std::string>() + " (sha256 " +
               ib["logs"][i]["sha256"].get<std::string>().substr(0, 12) + "...), in " + other + " " +
               ia["logs"][i]["path"].get<std::string>() + " (sha256 " +
               ia["logs"][i]["sha256"].get<std::string>().substr(0, 12) + "...)";
      }
    }
    for (const auto& [key, value] : ia.items()) {
      if (ib[key] != value) return "its " + key + where + " differ from " + other + "'s";
    }
  }
  return "its options differ from " + other + "'s";
}

void check_section_members(const fs::path& file, const Json& doc, std::string_view format) {
  const std::vector<const char*> needed = format == kEvalPartialFormat
                                              ? std::vector<const char*>{"evaluation"}
                                              : std::vector<const char*>{"a", "b", "rule"};
  for (const char* key : needed) {
    if (!doc.contains(key))
      throw file_error(file, std::string("a ") + std::string(format) + " needs \"" + key + "\"");
  }
}

Json read_partial(const fs::path& file, std::string_view format) {
  const std::string text = read_file(file);
  const Json doc = parse_json(text, file.string());
  require_schema(doc, kSchema, file.string(), text);
  const std::string got = doc["format"].get<std::string>();
  if (got != format) {
    throw file_error(file, "a " + got + ", not a " + std::string(format) +
                               " (evaluate merge takes what evaluate --shard wrote, compare merge what "
                               "compare --shard wrote)");
  }
  check_section_members(file, doc, format);
  if (doc["shard"]["index"].get<int>() > doc["shard"]["count"].get<int>()) {
    throw file_error(file, "shard " + std::to_string(doc["shard"]["index"].get<int>()) + " of " +
                               std::to_string(doc["shard"]["count"].get<int>()) + " does not exist");
  }
  if (fingerprint_of(got, body_of(doc)) != doc["fingerprint"].get<std::string>()) {
    throw file_error(
        file, "its fingerprint does not match its inputs: the file was changed after the shard wrote it");
  }
  return doc;
}

std::string shard_text(const Json& doc) {
  return std::to_string(doc["shard"]["index"].get<int>()) + "/" +
         std::to_string(doc["shard"]["count"].get<int>());
}

// The inputs of the section are still what the shards read.
void check_inputs_unchanged(const Json& inputs, const SemanticMap& map, const fs::path& file0) {
  const std::string map_path = inputs["map"].get<std::string>();
  if (map_content_hash(map) != inputs["map_content"].get<std::string>()) {
    throw Error(
        map_path +
        ": not the map the shards localized in (changed since? its content hash differs from the one in " +
        file0.string() + ")");
  }
  std::vector<Json> files(inputs["logs"].begin(), inputs["logs"].end());
  if (!inputs["rooms"].is_null()) files.push_back(inputs["rooms"]);
  for (const Json& f : files) {
    const fs::path path = f["path"].get<std::string>();
    if (sha256_file(path) != f["sha256"].get<std::string>()) {
      throw file_error(path, "changed since the shards read it (its SHA-256 differs from the one in " +
                                 file0.string() + ")");
    }
  }
}

MetricsConfig metrics_from(const Json& j) {
  MetricsConfig m;
  m.max_translation_error_m = j["max_translation_error_m"].get<double>();
  m.max_yaw_error_rad = j["max_yaw_error_rad"].get<double>();
  m.convergence_deadline_fraction = j["convergence_deadline_fraction"].get<double>();
  m.max_diverged_fraction = j["max_diverged_fraction"].get<double>();
  return m;
}

std::string run_name(const std::string& log, const std::string& method, int run) {
  return log + " " + method + " run " + std::to_string(run);
}

}  // namespace

Json evaluation_section(const EvaluationResult& r, const SemanticMap& map,
                        const std::optional<fs::path>& rooms) {
  Json inputs;
  inputs["floorcue"] = build_text();
  inputs["map"] = r.map;
  inputs["map_content"] = map_content_hash(map);
  inputs["level"] = r.level;
  inputs["logs"] = Json::array();
  for (const EvaluatedLog& l : r.logs) inputs["logs"].push_back(file_json(l.path));
  inputs["rooms"] = rooms ? file_json(*rooms) : Json(nullptr);
  inputs["parameters"] = parameters_json(r);
  inputs["planned_runs"] = r.planned_runs;
  Json s;
  s["inputs"] = inputs;
  s["logs"] = Json::array();
  for (const EvaluatedLog& l : r.logs) s["logs"].push_back({{"name", l.name}, {"rooms", l.room_source}});
  s["runs"] = Json::array();
  for (const EvaluatedRun& run : r.results) {
    s["runs"].push_back({{"job", run.job},
                         {"log", r.logs[run.log].name},
                         {"method", to_string(run.method)},
                         {"run", run.run},
                         {"seed", run.seed},
                         {"wall_s", round_to(run.wall_s, 3)},
                         {"trajectory", read_file(run.tum)}});
  }
  return s;
}

Json partial_document(const char* format, const Shard& shard, const Json& body) {
  Json doc;
  doc["format"] = format;
  doc["version"] = kPartialVersion;
  doc["shard"] = {{"index", shard.index}, {"count", shard.count}};
  doc["fingerprint"] = fingerprint_of(format, body);
  for (const auto& [key, value] : body.items()) doc[key] = value;
  return doc;
}

fs::path write_partial(const Json& doc, const fs::path& dir) {
  const Shard shard{doc["shard"]["index"].get<int>(), doc["shard"]["count"].get<int>()};
  const fs::path file = dir / partial_file_name(shard);
  const std::string text = dump_canonical(doc);
  require_schema(doc, kSchema, file.string(), text);
  fs::create_directories(dir);
  write_file_atomic(file, text);
  return file;
}

PartialSet read_partials(const std::vector<fs::path>& files, std::string_view format) {
  if (files.empty()) throw Error("merge needs the partial results of the shards (PART...)");
  PartialSet set;
  std::vector<Json> docs;
  for (const fs::path& f : files) docs.push_back(read_partial(f, format));
  set.count = docs[0]["shard"]["count"].get<int>();
  set.files.resize(static_cast<size_t>(set.count));
  set.docs.resize(static_cast<size_t>(set.count));
  const std::string first = files[0].string();
  for (size_t i = 0; i < docs.size(); ++i) {
    const Json& d = docs[i];
    if (d["shard"]["count"].get<int>() != set.count) {
      throw file_error(files[i], "shard " + shard_text(d) + ", but " + first + " is shard " +
                                     shard_text(docs[0]) +
                                     ": the partials come from splits into different numbers of shards");
    }
    if (d["fingerprint"] != docs[0]["fingerprint"]) {
      throw file_error(
          files[i], "not a shard of the same evaluation as " + first + ": " + difference(docs[0], d, first));
    }
    const size_t k = static_cast<size_t>(d["shard"]["index"].get<int>()) - 1;
    if (!set.files[k].empty()) {
      throw file_error(files[i], "shard " + shard_text(d) + " again (also " + set.files[k].string() + ")");
    }
    set.files[k] = files[i];
    set.docs[k] = d;
  }
  std::string missing;
  size_t n_missing = 0;
  for (int k = 1; k <= set.count; ++k) {
    if (!set.files[static_cast<size_t>(k) - 1].empty()) continue;
    missing += (missing.empty() ? "" : ", ") + Shard{k, set.count}.to_string() + " (" +
               partial_file_name({k, set.count}) + ")";
    ++n_missing;
  }
  if (n_missing > 0) {
    throw Error(std::string(n_missing == 1 ? "shard " : "shards ") + missing +
                (n_missing == 1 ? " is" : " are") + " missing: no partial result among the " +
                std::to_string(files.size()) +
                " given. A shard writes its part only when all its runs are done: did it fail? Run it "
                "again, then merge");
  }
  return set;
}

EvaluationResult merge_section(const PartialSet& set, const std::string& name, const SemanticMap& map,
                               size_t job_offset, size_t total_jobs, const fs::path& runs_dir) {
  const Json& first = set.docs[0][name];
  const Json& inputs = first["inputs"];
  const fs::path& file0 = set.files[0];
  check_inputs_unchanged(inputs, map, file0);

  const Json& p = inputs["parameters"];
  EvaluationResult r;
  r.map = inputs["map"].get<std::string>();
  r.level = inputs["level"].get<size_t>();
  for (const Json& m : p["methods"]) r.methods.push_back(method_from_string(m.get<std::string>()));
  r.runs = p["runs"].get<int>();
  r.localizer = parse_localizer_config(p["localizer"].dump(), file0.string() + " (parameters/localizer)");
  r.metrics = metrics_from(p["metrics"]);
  if (const auto t = p.find("track_std"); t != p.end()) {
    r.track_std = Pose2{(*t)[0].get<double>(), (*t)[1].get<double>(), (*t)[2].get<double>()};
  }
  std::vector<fs::path> log_paths;
  for (const Json& l : inputs["logs"]) log_paths.emplace_back(l["path"].get<std::string>());
  r.logs = read_evaluated_logs(log_paths);
  for (size_t i = 0; i < r.logs.size(); ++i)
    r.logs[i].room_source = first["logs"][i]["rooms"].get<std::string>();
  for (size_t k = 1; k < set.docs.size(); ++k) {
    if (set.docs[k][name]["logs"] != first["logs"]) {
      throw file_error(set.files[k],
                       "its logs' names or room classifiers differ from those in " + file0.string());
    }
  }
  r.results = plan_runs(r.logs, r.methods, r.runs, r.localizer.seed, runs_dir);
  r.planned_runs = r.results.size();
  if (r.planned_runs != inputs["planned_runs"].get<size_t>()) {
    throw file_error(file0, "plans " + std::to_string(inputs["planned_runs"].get<size_t>()) +
                                " runs, its parameters make " + std::to_string(r.planned_runs));
  }

  fs::create_directories(runs_dir);
  const size_t jobs = r.results.size();
  for (size_t k = 0; k < set.docs.size(); ++k) {
    const Shard shard{static_cast<int>(k) + 1, set.count};
    const size_t lo = std::clamp(shard.first_job(total_jobs), job_offset, job_offset + jobs) - job_offset;
    const size_t hi = std::clamp(shard.end_job(total_jobs), job_offset, job_offset + jobs) - job_offset;
    const Json& runs = set.docs[k][name]["runs"];
    const std::string what =
        name == "evaluation" ? "the " : "MAP_" + std::string(name == "a" ? "A" : "B") + "'s ";
    if (runs.size() != hi - lo) {
      throw file_error(set.files[k], "shard " + shard.to_string() + " holds " + std::to_string(runs.size()) +
                                         " of " + what + "runs, it should hold " + std::to_string(hi - lo));
    }
    for (size_t i = 0; i < runs.size(); ++i) {
      const Json& run = runs[i];
      EvaluatedRun& e = r.results[lo + i];
      const std::string expected = run_name(r.logs[e.log].name, to_string(e.method), e.run);
      const std::string got =
          run_name(run["log"].get<std::string>(), run["method"].get<std::string>(), run["run"].get<int>());
      if (run["job"].get<size_t>() != e.job || got != expected || run["seed"].get<uint64_t>() != e.seed) {
        throw file_error(set.files[k], "run " + std::to_string(i + 1) + " of shard " + shard.to_string() +
                                           " is " + got + ", expected " + expected + " (job " +
                                           std::to_string(e.job) + ")");
      }
      e.wall_s = run["wall_s"].get<double>();
      write_file_atomic(e.tum, run["trajectory"].get<std::string>());
      e.estimate = read_tum(e.tum);
      const LogTruth& truth = r.logs[e.log].truth;
      e.metrics = evaluate_trajectory(e.estimate, truth.ground_truth, truth.span, r.metrics);
    }
  }
  return r;
}

ShardRun run_evaluation_shard(const SemanticMap& map, const fs::path& map_path,
                              const std::vector<fs::path>& logs, EvaluationOptions options,
                              const Shard& shard, const fs::path& dir) {
  const size_t jobs = logs.size() * options.methods.size() * static_cast<size_t>(std::max(0, options.runs));
  options.run_job = [shard, jobs](size_t job) { return shard.holds(job, jobs); };
  ShardRun out;
  out.result = run_evaluation(map, map_path, logs, options);
  Json body;
  body["evaluation"] = evaluation_section(out.result, map, options.rooms);
  out.partial = write_partial(partial_document(kEvalPartialFormat, shard, body), dir);
  return out;
}

EvaluationResult merge_evaluation_partials(const std::vector<fs::path>& files, const MapLoader& load_map,
                                           const fs::path& report_dir, SemanticMap& map) {
  const PartialSet set = read_partials(files, kEvalPartialFormat);
  const Json& inputs = set.docs[0]["evaluation"]["inputs"];
  map = load_map(inputs["map"].get<std::string>());
  return merge_section(set, "evaluation", map, 0, inputs["planned_runs"].get<size_t>(), report_dir / "runs");
}

}  // namespace floorcue
