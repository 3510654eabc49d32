#include "core/signs/text_match.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace floorcue {

std::string fold_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char raw : text) {
    const auto c = static_cast<unsigned char>(raw);
    if (std::isalnum(c) == 0) continue;
    char f = static_cast<char>(std::tolower(c));
    switch (f) {
      case '0': f = 'o'; break;
      case '1': case 'i': f = 'l'; break;
      case '5': f = 's'; break;
      case '8': f = 'b'; break;
      case '2': f = 'z'; break;
      default: break;
    }
    out.push_back(f);
  }
  return out;
}

double text_similarity(std::string_view read, std::string_view sign) {
  const std::string a = fold_text(read);
  const std::string b = fold_text(sign);
  if (a.empty() && b.empty()) return 1.0;
  if (a.empty() || b.empty()) return 0.0;
  // Levenshtein distance, one row at a time.
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), size_t{0});
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return 1.0 - static_cast<double>(row[b.size()]) / static_cast<double>(std::max(a.size(), b.size()));
}

bool paper_text_match(std::string_view read, std::string_view name) {
  if (name.empty()) return false;
  if (read.find(name) != std::string_view::npos) return true;
  bool any = false;
  size_t start = 0;
  while (start <= name.size()) {
    const size_t end = std::min(name.find(' ', start), name.size());
    const std::string_view word = name.substr(start, end - start);
    if (!word.empty()) {
      if (read.find(word) == std::string_view::npos) return false;
      any = true;
    }
    start = end + 1;
  }
  return any;
}

std::vector<size_t> paper_text_matches(std::string_view read, const std::vector<std::string>& names) {
  std::vector<size_t> matched;
  for (size_t i = 0; i < names.size(); ++i) {
    if (paper_text_match(read, names[i])) matched.push_back(i);
  }
  std::vector<size_t> kept;
  for (const size_t i : matched) {
    const bool inside_another = std::any_of(matched.begin(), matched.end(), [&](size_t j) {
      return names[j] != names[i] && names[j].find(names[i]) != std::string::npos;
    });
    if (!inside_another) kept.push_back(i);
  }
  return kept;
}

}  // namespace floorcue
