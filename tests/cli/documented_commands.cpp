#include "tests/cli/documented_commands.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>

namespace floorcue::test {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string fold_space(const std::string& text) {
  std::string out;
  for (const std::string& w : words(text)) out += (out.empty() ? "" : " ") + w;
  return out;
}

// "  floorcue x  # why" -> "floorcue x".
std::string drop_comment(const std::string& line) {
  static const std::regex comment(R"((^|\s)#.*$)");
  return std::regex_replace(line, comment, "");
}

bool is_env_setting(const std::string& word) {
  static const std::regex env("[A-Z_][A-Z0-9_]*=.*");
  return std::regex_match(word, env);
}

bool is_subcommand_word(const std::string& word) {
  static const std::regex sub("[a-z][a-z-]*");
  return std::regex_match(word, sub);
}

bool is_program_under_build(const std::string& word) {
  if (!word.starts_with("build") || word.find('/') == std::string::npos || word.ends_with("/")) return false;
  const std::string first = word.substr(0, word.find('/'));
  static const std::regex build_dir("build[-A-Za-z0-9_]*");
  if (!std::regex_match(first, build_dir)) return false;
  const bool in_program_dir = word.find("/tests/") != std::string::npos ||
                              word.find("/cli/") != std::string::npos ||
                              word.find("/editor/") != std::string::npos;
  return in_program_dir && fs::path(word).filename().string().find('.') == std::string::npos;
}

bool is_source_executable(const fs::path& source_dir, const std::string& word) {
  if (word.find('/') == std::string::npos || word.starts_with("/") || word.starts_with("..")) return false;
  std::error_code ec;
  const fs::path p = source_dir / word;
  if (!fs::is_regular_file(p, ec)) return false;
  return (fs::status(p, ec).permissions() & fs::perms::owner_exec) != fs::perms::none;
}

bool is_command(const fs::path& source_dir, const std::string& text, bool inline_span) {
  std::vector<std::string> w = words(text);
  const auto env_end = std::find_if_not(w.begin(), w.end(), is_env_setting);
  w.erase(w.begin(), env_end);
  if (w.empty()) return false;
  const std::string& first = w[0];
  if (first == "floorcue" || first == "floorcue-editor") {
    if (w.size() == 1) return false;  // the program's name
    if (!inline_span) return true;
    return std::any_of(w.begin() + 1, w.end(), [](const std::string& a) { return !is_subcommand_word(a); });
  }
  if (first == "bash" || first == "ctest" || first == "cmake") return true;
  return is_program_under_build(first) || is_source_executable(source_dir, first);
}

}  // namespace

std::vector<DocumentedCommand> documented_commands(const fs::path& source_dir, const fs::path& markdown) {
  std::ifstream in(markdown);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::string file = fs::relative(markdown, source_dir).generic_string();
  std::vector<DocumentedCommand> out;
  // Code blocks; their lines are blanked in `prose` for the inline pass.
  std::vector<std::string> prose = lines;
  bool in_block = false;
  bool shell_block = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string trimmed = fold_space(lines[i]);
    if (trimmed.starts_with("```")) {
      in_block = !in_block;
      const std::string lang = trimmed.substr(3);
      shell_block = lang.empty() || lang == "sh" || lang == "bash" || lang == "console" || lang == "shell";
      prose[i].clear();
      continue;
    }
    if (!in_block) continue;
    prose[i].clear();
    if (!shell_block) continue;
    const size_t first = i;
    std::string text = drop_comment(lines[i]);
    // Continuations: a trailing backslash, or (a synopsis) the indented lines that follow.
    while (i + 1 < lines.size()) {
      const std::string& next = lines[i + 1];
      const bool backslash = fold_space(text).ends_with("\\");
      const std::string next_text = fold_space(drop_comment(next));
      const bool indented = !next.empty() && std::isspace(static_cast<unsigned char>(next[0])) != 0 &&
                            !next_text.empty() && !next_text.starts_with("```") &&
                            !is_command(source_dir, next_text, false);
      if (!backslash && !indented) break;
      if (backslash) text = fold_space(text).substr(0, fold_space(text).size() - 1);
      text += " " + drop_comment(next);
      prose[++i].clear();
    }
    text = fold_space(text);
    if (is_command(source_dir, text, false)) out.push_back({file, static_cast<int>(first) + 1, text});
  }
  // Inline code spans (they may wrap onto the next line, never over a blank line).
  std::string all;
  std::vector<size_t> line_start;
  for (const std::string& l : prose) {
    line_start.push_back(all.size());
    all += l + "\n";
  }
  for (size_t pos = 0; (pos = all.find('`', pos)) != std::string::npos;) {
    if (all.compare(pos, 2, "``") == 0) {
      pos = all.find_first_not_of('`', pos);
      continue;
    }
    const size_t end = all.find('`', pos + 1);
    if (end == std::string::npos) break;
    const std::string span = all.substr(pos + 1, end - pos - 1);
    if (span.find("\n\n") == std::string::npos) {
      const std::string text = fold_space(span);
      if (is_command(source_dir, text, true)) {
        const auto line = std::upper_bound(line_start.begin(), line_start.end(), pos) - line_start.begin();
        out.push_back({file, static_cast<int>(line), text});
      }
      pos = end + 1;
    } else {
      pos = pos + 1;
    }
  }
  return out;
}

std::vector<fs::path> documentation_files(const fs::path& source_dir) {
  std::vector<fs::path> docs;
  for (const auto& e : fs::directory_iterator(source_dir / "docs")) {
    if (e.is_regular_file() && e.path().extension() == ".md") docs.push_back(e.path());
  }
  std::sort(docs.begin(), docs.end());
  docs.insert(docs.begin(), source_dir / "README.md");
  return docs;
}

}  // namespace floorcue::test
