#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace floorcue {

// A parser callback for nlohmann's parse() that notes the first key appearing twice in one
// object (nlohmann itself keeps the last one silently). Used by parse_json and by the log's
// line parser; find_duplicate_key (json_text.hpp) then locates it for the message.
template <class Json>
class DuplicateKeyChecker {
 public:
  bool operator()(int depth, typename Json::parse_event_t event, Json& parsed) {
    using Event = typename Json::parse_event_t;
    const auto d = static_cast<size_t>(depth);
    if (event == Event::object_start) {
      if (keys_.size() <= d + 1) keys_.resize(d + 2);
      keys_[d + 1].clear();
    } else if (event == Event::key) {
      if (keys_.size() <= d) keys_.resize(d + 1);
      const std::string& key = parsed.template get_ref<const std::string&>();
      if (!keys_[d].insert(key).second && !found_) {
        found_ = true;
        duplicate_ = key;
      }
    }
    return true;
  }
  [[nodiscard]] bool found() const { return found_; }  // a key may be "": the flag says it
  [[nodiscard]] const std::string& key() const { return duplicate_; }

 private:
  std::vector<std::set<std::string>> keys_;  // keys of the open object at each depth
  bool found_ = false;
  std::string duplicate_;
};

}  // namespace floorcue
