#include "editor/document/lint_runner.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "core/map/native_format.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {
constexpr const char* kLintConfigName = "lint.json";
}  // namespace

LintRunner::LintRunner(QObject* parent) : QObject(parent), jobs_(this, kDefaultDelayMs, [this] { run_now(); }) {}

LintRunner::~LintRunner() { jobs_.wait(); }

void LintRunner::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  jobs_.invalidate();
  report_ = {};
  if (document_ == nullptr) {
    jobs_.stop_timer();
    emit reportReady(report_);
    return;
  }
  // Every model change goes through the undo stack, except the category list and level
  // switches, which have their own signals.
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, [this] { jobs_.schedule(); });
  connect(document_, &MapDocument::levelChanged, this, [this] { jobs_.schedule(); });
  connect(document_, &MapDocument::pathChanged, this, [this] {
    load_config();
    jobs_.schedule();
  });
  load_config();
  run_now();
}

void LintRunner::load_config() {
  config_ = {};
  if (document_ == nullptr || document_->path().empty()) return;
  const std::filesystem::path file = document_->map().base_dir() / kLintConfigName;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return;
  try {
    config_ = load_lint_config(file.string());
  } catch (const std::exception& e) {
    emit configProblem(QString::fromStdString(e.what()));
  }
}

void LintRunner::run_now() {
  jobs_.stop_timer();
  if (document_ == nullptr || !jobs_.begin()) return;
  emit started();
  // The worker gets its own copy: the GUI keeps editing the document meanwhile.
  auto map = std::make_shared<SemanticMap>(document_->map());
  const LintConfig config = config_;
  jobs_.start(
      [map, config] {
        const std::string text = to_canonical_text(*map);
        LintInputs inputs;
        inputs.file = map->path.empty() ? "untitled" : map->path.string();
        inputs.text = text;
        return lint_map(*map, config, inputs);
      },
      [this](uint64_t generation, LintReport report) { deliver(generation, std::move(report)); });
}

void LintRunner::deliver(uint64_t generation, LintReport report) {
  jobs_.finish();
  if (generation == jobs_.generation()) {
    report_ = std::move(report);
    emit reportReady(report_);
  }
  // Newer edits: lint again, unless the debounce timer is about to.
  if (jobs_.rerun_needed(generation)) run_now();
}

}  // namespace floorcue::editor
