#include "core/common/schema.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"

namespace floorcue {

namespace {

// valijson's context is {"<root>", "[levels]", "[0]", ...}; turn it into a JSON pointer.
std::string context_to_pointer(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& part : context) {
    if (part == "<root>" || part.size() < 2 || part.front() != '[' || part.back() != ']') continue;
    std::string token = part.substr(1, part.size() - 2);
    if (token.size() >= 2 && token.front() == '"' && token.back() == '"') {
      token = token.substr(1, token.size() - 2);
    }
    pointer = json_pointer_append(pointer, token);
  }
  return pointer;
}

// " (got string \"x\")": what was found, so the message says expected vs. got.
std::string describe_value(const nlohmann::json& doc, const std::string& pointer) {
  try {
    const nlohmann::json& v = doc.at(nlohmann::json::json_pointer(pointer));
    std::string shown = v.dump();
    if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
    return std::string(" (got ") + v.type_name() + " " + shown + ")";
  } catch (const nlohmann::json::exception&) {
    return "";
  }
}

// The subschema that describes the value at `pointer`: properties, items and
// additionalProperties are followed, and local "$ref"s; nullptr when something else (oneOf...)
// is in the way. Used on the error path only, to say what was expected in plain words.
const nlohmann::json* resolve_ref(const nlohmann::json& root, const nlohmann::json* s) {
  for (int hops = 0; s != nullptr && s->is_object() && s->contains("$ref") && hops < 16; ++hops) {
    const std::string ref = s->at("$ref").is_string() ? s->at("$ref").get<std::string>() : "";
    if (ref.rfind('#', 0) != 0) return nullptr;
    const nlohmann::json::json_pointer target(ref.substr(1));
    if (!root.contains(target)) return nullptr;
    s = &root.at(target);
  }
  return s;
}

const nlohmann::json* subschema(const nlohmann::json& root, const std::string& pointer) {
  const nlohmann::json* s = resolve_ref(root, &root);
  size_t start = 0;
  while (s != nullptr && start < pointer.size()) {
    const size_t end = std::min(pointer.find('/', start + 1), pointer.size());
    std::string token = pointer.substr(start + 1, end - start - 1);
    for (size_t at = token.find("~1"); at != std::string::npos; at = token.find("~1", at))
      token.replace(at, 2, "/");
    for (size_t at = token.find("~0"); at != std::string::npos; at = token.find("~0", at + 1))
      token.replace(at, 2, "~");
    start = end;
    if (!s->is_object()) return nullptr;
    const auto props = s->find("properties");
    const auto items = s->find("items");
    const auto extra = s->find("additionalProperties");
    if (props != s->end() && props->is_object() && props->contains(token)) {
      s = &props->at(token);
    } else if (items != s->end() && items->is_object()) {
      s = &*items;
    } else if (extra != s->end() && extra->is_object()) {
      s = &*extra;
    } else {
      return nullptr;
    }
    s = resolve_ref(root, s);
  }
  return s;
}

std::string type_phrase(const nlohmann::json& type) {
  static const std::map<std::string, std::string> kPhrases{
      {"number", "a number"}, {"integer", "an integer"},    {"string", "a string"}, {"object", "an object"},
      {"array", "an array"},  {"boolean", "true or false"}, {"null", "null"}};
  std::string out;
  for (const auto& t : type.is_array() ? type : nlohmann::json::array({type})) {
    if (!t.is_string()) continue;
    const auto it = kPhrases.find(t.get<std::string>());
    out += (out.empty() ? "" : " or ") + (it == kPhrases.end() ? t.get<std::string>() : it->second);
  }
  return out;
}

// valijson's description of a violation, said as what was expected where the schema tells.
// `pointer` may move to the offending key (an unknown property).
std::string plain_description(const std::string& description, const nlohmann::json& schema,
                              std::string& pointer) {
  static const std::string kUnknown =
      "Object contains a property that could not be validated using 'properties' or 'additionalProperties' "
      "constraints: '";
  if (description.rfind(kUnknown, 0) == 0 && description.size() > kUnknown.size() + 2) {
    const std::string key = description.substr(kUnknown.size(), description.size() - kUnknown.size() - 2);
    pointer = json_pointer_append(pointer, key);
    return "unknown key \"" + key + "\"";
  }
  static const std::string kBound = "Expected number ";  // "... greater than 0.000000"
  if (description.rfind(kBound, 0) == 0) {
    std::string out = "expected a number " + description.substr(kBound.size());
    const size_t dot = out.rfind('.');
    if (dot != std::string::npos && out.find_first_not_of("0123456789", dot + 1) == std::string::npos) {
      const size_t last = out.find_last_not_of('0');
      out.erase(last == dot ? dot : last + 1);  // 0.000000 -> 0, 0.500000 -> 0.5
    }
    return out;
  }
  const nlohmann::json* s = subschema(schema, pointer);
  if (s == nullptr || !s->is_object()) return description;
  if (description == "Value type not permitted by 'type' constraint." && s->contains("type")) {
    const std::string phrase = type_phrase(s->at("type"));
    if (!phrase.empty()) return "expected " + phrase;
  }
  if (description == "Failed to match against any enum values." && s->contains("enum")) {
    std::string values;
    for (const auto& v : s->at("enum")) values += (values.empty() ? "" : ", ") + v.dump();
    return "expected one of " + values;
  }
  if (description == "Failed to match expected value set by 'const' constraint." && s->contains("const")) {
    return "expected " + s->at("const").dump();
  }
  if (description == "Failed to match regex specified by 'pattern' constraint." && s->contains("pattern")) {
    return "expected a string matching " + s->at("pattern").get<std::string>();
  }
  return description;
}

// valijson reads an unsigned integer above INT64_MAX as a negative one ("2^64 - 1 is below 0"):
// such integers are reported first, as too large for every format floorcue reads.
void find_huge_integers(const nlohmann::json& j, const std::string& pointer, std::vector<SchemaViolation>& out) {
  if (j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)) {
    out.push_back({pointer, "integer " + j.dump() + " is too large (at most 9223372036854775807)"});
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) find_huge_integers(value, json_pointer_append(pointer, key), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) find_huge_integers(j[i], json_pointer_append(pointer, i), out);
  }
}

const valijson::Schema& compiled_schema(std::string_view name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<valijson::Schema>, std::less<>> cache;
  std::lock_guard lock(mutex);
  const auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  const std::string_view text = embedded_schema(name);
  if (text.empty()) throw Error("internal: no embedded schema named " + std::string(name));
  const nlohmann::json schema_doc = nlohmann::json::parse(text);
  auto schema = std::make_unique<valijson::Schema>();
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter adapter(schema_doc);
  parser.populateSchema(adapter, *schema);
  return *cache.emplace(std::string(name), std::move(schema)).first->second;
}

}  // namespace

std::vector<SchemaViolation> schema_violations(const nlohmann::ordered_json& doc,
                                               std::string_view schema_file_name) {
  const valijson::Schema& schema = compiled_schema(schema_file_name);
  // valijson's adapter takes nlohmann::json; key order does not matter for validation.
  const nlohmann::json plain = nlohmann::json::parse(doc.dump());
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(plain);
  std::vector<SchemaViolation> out;
  find_huge_integers(plain, "", out);
  if (!out.empty()) return out;
  if (validator.validate(schema, target, &results)) return out;
  const nlohmann::json schema_doc = nlohmann::json::parse(embedded_schema(schema_file_name));
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    std::string pointer = context_to_pointer(error.context);
    const std::string description = plain_description(error.description, schema_doc, pointer);
    out.push_back({pointer, description + describe_value(plain, pointer)});
  }
  // valijson reports the enclosing failures ("Failed to validate item #0 ...") too; the
  // deepest pointer is the most useful one to show first.
  std::stable_sort(out.begin(), out.end(), [](const SchemaViolation& a, const SchemaViolation& b) {
    return a.pointer.size() > b.pointer.size();
  });
  return out;
}

void require_schema(const nlohmann::ordered_json& doc, std::string_view schema_file_name,
                    const std::string& file, std::string_view text) {
  const auto violations = schema_violations(doc, schema_file_name);
  if (violations.empty()) return;
  const SchemaViolation& v = violations.front();
  const JsonLineIndex lines(text);
  throw Error(v.message, {file, lines.line_of(v.pointer), 0, v.pointer.empty() ? "/" : v.pointer});
}

}  // namespace floorcue
