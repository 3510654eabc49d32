#include "core/common/schema.hpp"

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
  if (validator.validate(schema, target, &results)) return out;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    const std::string pointer = context_to_pointer(error.context);
    out.push_back({pointer, error.description + describe_value(plain, pointer)});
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
