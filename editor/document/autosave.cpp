#include "editor/document/autosave.hpp"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFileInfo>
#include <QStandardPaths>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace fs = std::filesystem;

namespace {

constexpr const char* kUntitledPrefix = "untitled-";
constexpr const char* kSuffix = ".autosave.floorcue.json";

QDateTime modified_time(const fs::path& path) {
  return QFileInfo(QString::fromStdString(path.string())).lastModified();
}

}  // namespace

Autosave::Autosave(QObject* parent) : QObject(parent) {
  timer_.setInterval(kDefaultIntervalMs);
  connect(&timer_, &QTimer::timeout, this, &Autosave::save_now);
}

Autosave::~Autosave() = default;

fs::path Autosave::folder() {
  return fs::path(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
         "autosave";
}

fs::path Autosave::file_for(const fs::path& map_path) {
  const std::string absolute = fs::absolute(map_path).lexically_normal().string();
  const QByteArray hash =
      QCryptographicHash::hash(QByteArray::fromStdString(absolute), QCryptographicHash::Sha1);
  std::string stem = map_path.filename().string();
  if (const size_t dot = stem.find('.'); dot != std::string::npos) stem.resize(dot);
  return folder() / (stem + "-" + hash.toHex().left(16).toStdString() + kSuffix);
}

void Autosave::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  file_.clear();
  pending_ = false;
  untitled_name_ = folder() / (kUntitledPrefix +
                               QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss-zzz").toStdString() +
                               "-" + std::to_string(QCoreApplication::applicationPid()) + kSuffix);
  if (document_ == nullptr) {
    timer_.stop();
    return;
  }
  connect(document_->undo_stack(), &QUndoStack::indexChanged, this, [this] { pending_ = true; });
  connect(document_, &MapDocument::pathChanged, this, [this] {
    discard();  // the copy is named after the old path
    pending_ = true;
  });
  // Content that is unsaved from the start (recovered, new) is kept at once.
  pending_ = document_->is_modified();
  timer_.start();
}

fs::path Autosave::target() const {
  return document_->path().empty() ? untitled_name_ : file_for(document_->path());
}

void Autosave::save_now() {
  if (document_ == nullptr) return;
  if (!document_->is_modified()) {
    discard();
    return;
  }
  if (!pending_ && !file_.empty()) return;
  try {
    const fs::path path = target();
    fs::create_directories(path.parent_path());
    write_file_atomic(path, to_canonical_text(document_->map()));
    file_ = path;
    pending_ = false;
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void Autosave::discard() {
  std::error_code ignored;
  if (!file_.empty()) fs::remove(file_, ignored);
  // Also a copy this session did not write: the one recovered from a crash.
  if (document_ != nullptr) fs::remove(target(), ignored);
  file_.clear();
}

std::optional<RecoveryCandidate> Autosave::find_recovery(const fs::path& map_path) {
  const fs::path file = file_for(map_path);
  std::error_code error;
  if (!fs::is_regular_file(file, error)) return std::nullopt;
  return RecoveryCandidate{file, map_path, modified_time(file)};
}

std::vector<RecoveryCandidate> Autosave::untitled_recoveries() {
  std::vector<RecoveryCandidate> found;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(kUntitledPrefix) && name.ends_with(kSuffix)) {
      found.push_back({entry.path(), {}, modified_time(entry.path())});
    }
  }
  return found;
}

void Autosave::remove(const RecoveryCandidate& candidate) {
  std::error_code ignored;
  fs::remove(candidate.autosave, ignored);
}

}  // namespace floorcue::editor
