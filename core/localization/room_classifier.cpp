#include "core/localization/room_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"

namespace floorcue {

std::vector<std::string> RoomClassifier::untrained_categories() const {
  std::vector<bool> seen(categories.size(), false);
  for (const Sample& s : samples) {
    if (s.category >= 0 && static_cast<size_t>(s.category) < seen.size()) seen[static_cast<size_t>(s.category)] = true;
  }
  std::vector<std::string> out;
  for (size_t c = 0; c < categories.size(); ++c) {
    if (!seen[c]) out.push_back(categories[c]);
  }
  return out;
}

std::vector<double> RoomClassifier::probabilities(const std::vector<float>& counts) const {
  std::vector<double> p(categories.size(), 0.0);
  if (samples.empty() || k < 1) return p;
  std::vector<std::pair<double, size_t>> dist;
  dist.reserve(samples.size());
  for (size_t s = 0; s < samples.size(); ++s) {
    double d2 = 0.0;
    for (size_t c = 0; c < counts.size() && c < samples[s].counts.size(); ++c) {
      const double d = static_cast<double>(counts[c]) - static_cast<double>(samples[s].counts[c]);
      d2 += d * d;
    }
    dist.emplace_back(d2, s);
  }
  const size_t kk = std::min(static_cast<size_t>(k), dist.size());
  std::partial_sort(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(kk), dist.end());
  for (size_t i = 0; i < kk; ++i) p[static_cast<size_t>(samples[dist[i].second].category)] += 1.0 / static_cast<double>(kk);
  return p;
}

std::vector<float> RoomClassifier::features(const std::vector<std::string>& class_names,
                                            const std::vector<float>& counts) const {
  std::vector<float> out(classes.size(), 0.0F);
  for (size_t i = 0; i < class_names.size() && i < counts.size(); ++i) {
    const auto it = std::find(classes.begin(), classes.end(), class_names[i]);
    if (it != classes.end()) out[static_cast<size_t>(it - classes.begin())] = counts[i];
  }
  return out;
}

nlohmann::ordered_json to_json(const RoomClassifier& c) {
  nlohmann::ordered_json j;
  j["format"] = RoomClassifier::kFormat;
  j["version"] = RoomClassifier::kVersion;
  j["k"] = c.k;
  j["classes"] = c.classes;
  j["categories"] = c.categories;
  j["samples"] = nlohmann::ordered_json::array();
  for (const auto& s : c.samples) {
    j["samples"].push_back({{"category", c.categories.at(static_cast<size_t>(s.category))}, {"counts", s.counts}});
  }
  return j;
}

RoomClassifier parse_room_classifier(std::string_view text, const std::string& file) {
  const nlohmann::ordered_json j = parse_json(text, file);
  require_schema(j, "rooms-knn.schema.json", file, text);
  const JsonLineIndex lines(text);
  RoomClassifier c;
  c.k = j["k"].get<int>();
  c.classes = j["classes"].get<std::vector<std::string>>();
  c.categories = j["categories"].get<std::vector<std::string>>();
  const auto& samples = j["samples"];
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::string pointer = "/samples/" + std::to_string(i);
    RoomClassifier::Sample s;
    const auto name = samples[i]["category"].get<std::string>();
    const auto it = std::find(c.categories.begin(), c.categories.end(), name);
    if (it == c.categories.end()) {
      throw Error("category \"" + name + "\" is not in \"categories\"",
                  {file, lines.line_of(pointer + "/category"), 0, pointer + "/category"});
    }
    s.category = static_cast<int>(it - c.categories.begin());
    s.counts = samples[i]["counts"].get<std::vector<float>>();
    for (size_t n = 0; n < s.counts.size(); ++n) {
      if (!std::isfinite(s.counts[n])) {  // a double beyond float's 3.4e38 becomes inf
        const std::string at = pointer + "/counts/" + std::to_string(n);
        throw Error("count " + samples[i]["counts"][n].dump() + " is beyond the range of a float (3.4e38)",
                    {file, lines.line_of(at), 0, at});
      }
    }
    if (s.counts.size() != c.classes.size()) {
      throw Error("\"counts\" must have one entry per class (" + std::to_string(c.classes.size()) + ")",
                  {file, lines.line_of(pointer + "/counts"), 0, pointer + "/counts"});
    }
    c.samples.push_back(std::move(s));
  }
  return c;
}

RoomClassifier load_room_classifier(const std::filesystem::path& path) {
  return parse_room_classifier(read_file(path), path.string());
}

void save_room_classifier(const RoomClassifier& classifier, const std::filesystem::path& path) {
  write_file_atomic(path, dump_canonical(to_json(classifier)));
}

}  // namespace floorcue
