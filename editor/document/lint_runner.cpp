#include "editor/document/lint_runner.hpp"

#include <filesystem>
#include <utility>

#include "core/map/native_format.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {
constexpr const char* kLintConfigName = "lint.json";
}  // namespace

LintRunner::LintRunner(QObject* parent) : QObject(parent) {
  timer_.setSingleShot(true);
  timer_.setInterval(kDefaultDelayMs);
  pool_.setMaxThreadCount(1);
  connect(&timer_, &QTimer::timeout, this, &LintRunner::run_now);
}

LintRunner::~LintRunner() { pool_.waitForDone(); }

void LintRunner::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  ++generation_;
  report_ = {};
  if (document_ == nullptr) {
    timer_.stop();
    emit reportReady(report_);
    return;
  }
  // Every model change goes through the undo stack, except the category list and level
  // switches, which have their own signals.
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, &LintRunner::schedule);
  connect(document_, &MapDocument::levelChanged, this, &LintRunner::schedule);
  connect(document_, &MapDocument::pathChanged, this, [this] {
    load_config();
    schedule();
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

void LintRunner::schedule() {
  ++generation_;
  timer_.start();
}

void LintRunner::run_now() {
  timer_.stop();
  if (document_ == nullptr) return;
  if (running_) {
    rerun_ = true;
    return;
  }
  running_ = true;
  rerun_ = false;
  emit started();
  // The worker gets its own copy: the GUI keeps editing the document meanwhile.
  const uint64_t generation = generation_;
  auto map = std::make_shared<SemanticMap>(document_->map());
  const LintConfig config = config_;
  pool_.start([this, generation, map, config] {
    const std::string text = to_canonical_text(*map);
    LintInputs inputs;
    inputs.file = map->path.empty() ? "untitled" : map->path.string();
    inputs.text = text;
    LintReport report = lint_map(*map, config, inputs);
    QMetaObject::invokeMethod(
        this, [this, generation, r = std::move(report)]() mutable { deliver(generation, std::move(r)); },
        Qt::QueuedConnection);
  });
}

void LintRunner::deliver(uint64_t generation, LintReport report) {
  running_ = false;
  if (generation == generation_) {
    report_ = std::move(report);
    emit reportReady(report_);
  }
  // Newer edits: lint again, unless the debounce timer is about to.
  if (rerun_ || (generation != generation_ && !timer_.isActive())) run_now();
}

}  // namespace floorcue::editor
