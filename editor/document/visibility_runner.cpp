#include "editor/document/visibility_runner.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <utility>

#include <QThread>

#include "core/localization/localization_map.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

struct VisibilityRunner::Result {
  std::shared_ptr<const VisibilityMap> map;
  Source source = Source::kNone;
  QString rebuilt_because;
  QString error;
};

namespace {

// The cache file's maps when it matches the map as it is, else a fresh build of `level`.
std::pair<VisibilityMap, std::string> load_level(const SemanticMap& map, size_t level,
                                                 const VisibilityConfig& config) {
  if (map.path.empty()) return {VisibilityMap::build(map, level, config), "the map was never saved"};
  // The editor's map may have unsaved edits: a file it does not match is left as it is.
  CachedVisibility cached =
      load_or_build_visibility(map, config, default_visibility_cache_path(map.path), false);
  return {std::move(cached.levels.at(level)), cached.rebuilt_because};
}

}  // namespace

VisibilityRunner::VisibilityRunner(QObject* parent)
    : QObject(parent),
      config_(localizer_visibility_config(SemanticSection{}, 1)),
      jobs_(this, kDefaultDelayMs, [this] { run_now(); }) {
  // Leave a core to the GUI; the result does not depend on the thread count.
  config_.threads = std::max(1, QThread::idealThreadCount() - 1);
}

VisibilityRunner::~VisibilityRunner() { jobs_.wait(); }

void VisibilityRunner::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  map_.reset();
  source_ = Source::kNone;
  rebuilt_because_.clear();
  error_.clear();
  jobs_.invalidate();
  jobs_.stop_timer();
  if (document_ == nullptr) {
    emit mapReady();
    return;
  }
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, [this] { jobs_.schedule(); });
  connect(document_, &MapDocument::levelChanged, this, &VisibilityRunner::reload);
  connect(document_, &MapDocument::pathChanged, this, &VisibilityRunner::reload);
  reload();
}

void VisibilityRunner::reload() {
  reload_ = true;
  map_.reset();
  jobs_.invalidate();
  run_now();
}

QString VisibilityRunner::status_text() const {
  if (!error_.isEmpty()) return tr("Visibility unavailable: %1").arg(error_);
  if (map_ == nullptr) return document_ == nullptr ? QString() : tr("Building the visibility map\u2026");
  QString from;
  switch (source_) {
    case Source::kCache:
      from = tr("read from the cache file");
      break;
    case Source::kBuilt:
      from = tr("built (%1)").arg(rebuilt_because_);
      break;
    case Source::kIncremental:
      from = tr("updated incrementally after the last edit");
      break;
    case Source::kUnchanged:
    case Source::kNone:
      from = tr("unchanged by the last edit");
      break;
  }
  return up_to_date() ? tr("Up to date: %1").arg(from) : tr("Stale (updating after an edit\u2026)");
}

void VisibilityRunner::run_now() {
  jobs_.stop_timer();
  if (document_ == nullptr || !jobs_.begin()) return;
  emit started();
  const bool reload = reload_ || map_ == nullptr;
  reload_ = false;
  auto map = std::make_shared<SemanticMap>(document_->map());
  const auto level = static_cast<size_t>(document_->level_index());
  std::shared_ptr<const VisibilityMap> base = map_;
  const VisibilityConfig config = config_;
  jobs_.start(
      [reload, map, level, base, config] {
        Result r;
        try {
          if (reload) {
            auto [vis, why] = load_level(*map, level, config);
            r.map = std::make_shared<const VisibilityMap>(std::move(vis));
            r.source = why.empty() ? Source::kCache : Source::kBuilt;
            r.rebuilt_because = QString::fromStdString(why);
          } else {
            auto vis = std::make_shared<VisibilityMap>(*base);
            const VisibilityMap::Update u = vis->update(*map, level, config.threads);
            r.source = u == VisibilityMap::Update::kIncremental ? Source::kIncremental
                       : u == VisibilityMap::Update::kRebuilt   ? Source::kBuilt
                                                                : Source::kUnchanged;
            if (u == VisibilityMap::Update::kRebuilt)
              r.rebuilt_because = QStringLiteral("the floor plan or classes changed");
            r.map = std::move(vis);
          }
        } catch (const std::exception& e) {
          r.error = QString::fromStdString(e.what());
        }
        return r;
      },
      [this](uint64_t generation, Result r) { deliver(generation, std::move(r)); });
}

void VisibilityRunner::deliver(uint64_t generation, Result result) {
  jobs_.finish();
  // A reload requested meanwhile (another level, another file) makes this result useless even
  // as a base for an incremental update.
  if (!reload_ || generation == jobs_.generation()) {
    error_ = result.error;
    if (result.error.isEmpty()) {
      map_ = std::move(result.map);
      source_ = result.source;
      rebuilt_because_ = result.rebuilt_because;
      delivered_ = generation;
    } else {
      map_.reset();
      emit failed(error_);
    }
    emit mapReady();
  }
  if (jobs_.rerun_needed(generation)) run_now();
}

}  // namespace floorcue::editor
