#include "editor/app/file_controller.hpp"

#include <QFileInfo>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "editor/app/recent_files.hpp"
#include "editor/app/user_prompts.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace fs = std::filesystem;

namespace {

QString qpath(const fs::path& path) { return QString::fromStdString(path.string()); }
QString diagnostics_text(const Diagnostics& diagnostics) {
  constexpr size_t kShown = 30;
  QStringList lines;
  for (size_t i = 0; i < diagnostics.size() && i < kShown; ++i) {
    const Diagnostic& d = diagnostics[i];
    const std::string where = d.where.to_string();
    lines << QString::fromStdString((where.empty() ? "" : where + ": ") + d.message);
  }
  if (diagnostics.size() > kShown)
    lines << QObject::tr("\u2026 and %1 more").arg(diagnostics.size() - kShown);
  return lines.join('\n');
}

QString map_filter() { return QObject::tr("floorcue maps (*.floorcue.json);;All files (*)"); }

}  // namespace

FileController::FileController(QWidget* window, UserPrompts* prompts, QObject* parent)
    : QObject(parent), window_(window), prompts_(prompts) {
  connect(&autosave_, &Autosave::failed, this,
          [this](const QString& why) { emit statusMessage(tr("Autosave failed: %1").arg(why)); });
}

FileController::~FileController() { autosave_.set_document(nullptr); }

QString FileController::document_name() const {
  if (document_ == nullptr) return {};
  return document_->path().empty() ? tr("untitled") : qpath(document_->path().filename());
}

void FileController::install(std::unique_ptr<MapDocument> document) {
  autosave_.set_document(nullptr);
  std::unique_ptr<MapDocument> old = std::move(document_);
  document_ = std::move(document);
  autosave_.set_document(document_.get());
  emit documentChanged(document_.get());  // views switch before the old document goes away
}

bool FileController::open(const fs::path& path) {
  if (is_maphisto_path(path)) return import_maphisto(path);
  std::unique_ptr<MapDocument> loaded;
  try {
    // Fingerprint the very bytes that were parsed, so a change right after reading is caught.
    const std::string text = read_file(path);
    loaded = std::make_unique<MapDocument>(parse_semantic_map(text, path));
    loaded->mark_saved(path, fingerprint_bytes(path, text));
  } catch (const std::exception& e) {
    prompts_->show_error(window_, tr("Cannot open %1").arg(qpath(path.filename())),
                         QString::fromStdString(e.what()));
    return false;  // nothing changed: the current document stays open and untouched
  }
  // Work that was not saved before a crash: offer it back on top of the file.
  if (const auto kept = Autosave::find_recovery(path)) {
    if (prompts_->ask_recover(window_, qpath(path), kept->written)) {
      try {
        SemanticMap recovered = parse_semantic_map(read_file(kept->autosave), path);
        auto document = std::make_unique<MapDocument>(std::move(recovered));
        document->mark_saved(path, loaded->disk_fingerprint());  // what is on disk is the file
        document->mark_unsaved_content();
        loaded = std::move(document);
      } catch (const std::exception& e) {
        prompts_->show_error(window_, tr("Cannot recover"), QString::fromStdString(e.what()));
      }
    } else {
      Autosave::remove(*kept);
    }
  }
  if (!close_document()) return false;
  RecentFiles::add(qpath(path));
  install(std::move(loaded));
  emit statusMessage(tr("Opened %1").arg(qpath(path)));
  return true;
}

bool FileController::new_from_floor_plan(const NewMapRequest& request) {
  try {
    SemanticMap map = new_map_from_floor_plan(request);
    if (!close_document()) return false;
    adopt(std::move(map));
    return true;
  } catch (const std::exception& e) {
    prompts_->show_error(window_, tr("Cannot read the floor plan"), QString::fromStdString(e.what()));
    return false;
  }
}

bool FileController::import_maphisto(const fs::path& path) {
  try {
    MaphistoImport imported = floorcue::import_maphisto(path);
    const fs::path folder = fs::is_directory(path) ? path : path.parent_path();
    if (imported.map.name.empty())
      imported.map.name = fs::absolute(folder).lexically_normal().filename().string();
    if (!close_document()) return false;
    adopt(std::move(imported.map));
    emit statusMessage(tr("Imported %1: save it as a floorcue map to keep it").arg(qpath(path)));
    if (!imported.warnings.empty()) {
      prompts_->show_notes(window_, tr("Imported with %1 repaired defects").arg(imported.warnings.size()),
                           diagnostics_text(imported.warnings));
    }
    return true;
  } catch (const std::exception& e) {
    prompts_->show_error(window_, tr("Cannot import %1").arg(qpath(path)), QString::fromStdString(e.what()));
    return false;
  }
}

bool FileController::export_maphisto(const fs::path& dir) {
  if (document_ == nullptr) return false;
  if (fs::exists(dir / kMaphistoConfigName) &&
      !prompts_->ask_confirm(window_, tr("Replace MAPhisto folder"),
                             tr("%1 already holds a MAPhisto map. Replace its files?").arg(qpath(dir)))) {
    return false;
  }
  try {
    const Diagnostics notes =
        floorcue::export_maphisto(document_->map(), static_cast<size_t>(document_->level_index()), dir);
    emit statusMessage(tr("Exported %1").arg(qpath(dir)));
    if (!notes.empty())
      prompts_->show_notes(window_, tr("Exported to %1").arg(qpath(dir)), diagnostics_text(notes));
    return true;
  } catch (const std::exception& e) {
    prompts_->show_error(window_, tr("Cannot export to %1").arg(qpath(dir)),
                         QString::fromStdString(e.what()));
    return false;
  }
}

bool FileController::export_maphisto_dialog() {
  if (document_ == nullptr) return false;
  const auto dir = prompts_->ask_folder(window_, tr("Export MAPhisto folder"));
  return dir && export_maphisto(*dir);
}

void FileController::adopt(SemanticMap map) {
  auto document = std::make_unique<MapDocument>(std::move(map));
  document->mark_unsaved_content();
  install(std::move(document));
}

bool FileController::write(const fs::path& path) {
  // Never overwrite what someone else wrote since we read or wrote the file.
  const DiskFingerprint now = fingerprint_file(path);
  const bool same_file = !document_->path().empty() && fs::absolute(path) == fs::absolute(document_->path());
  if (same_file && document_->disk_fingerprint().content_differs(now) && now.exists &&
      !prompts_->ask_overwrite_changed(window_, qpath(path), now.modified)) {
    emit statusMessage(tr("Not saved: %1 changed on disk").arg(qpath(path)));
    return false;
  }
  try {
    document_->save(path);
  } catch (const std::exception& e) {
    prompts_->show_error(window_, tr("Cannot save %1").arg(qpath(path.filename())),
                         QString::fromStdString(e.what()));
    return false;
  }
  autosave_.discard();
  RecentFiles::add(qpath(path));
  emit statusMessage(tr("Saved %1").arg(qpath(path)));
  return true;
}

bool FileController::save() {
  if (document_ == nullptr) return false;
  if (document_->path().empty()) return save_as_dialog();
  return write(document_->path());
}

bool FileController::save_as(const fs::path& path) { return document_ != nullptr && write(path); }

bool FileController::save_as_dialog() {
  if (document_ == nullptr) return false;
  QString suggested = document_->path().empty()
                          ? QString::fromStdString(document_->map().name) + ".floorcue.json"
                          : qpath(document_->path());
  const auto path = prompts_->ask_save_path(window_, tr("Save map as"), suggested, map_filter());
  return path && save_as(*path);
}

bool FileController::close_document() {
  if (document_ == nullptr || !document_->is_modified()) {
    autosave_.discard();
    return true;
  }
  switch (prompts_->ask_save_changes(window_, document_name())) {
    case UserPrompts::SaveChoice::kSave:
      return save();
    case UserPrompts::SaveChoice::kDiscard:
      autosave_.discard();
      return true;
    case UserPrompts::SaveChoice::kCancel:
      return false;
  }
  return false;
}

void FileController::offer_untitled_recovery() {
  for (const RecoveryCandidate& kept : Autosave::untitled_recoveries()) {
    if (!prompts_->ask_recover(window_, tr("an untitled map"), kept.written)) {
      Autosave::remove(kept);
      continue;
    }
    try {
      SemanticMap map = parse_semantic_map(read_file(kept.autosave), kept.autosave);
      map.path.clear();
      Autosave::remove(kept);
      if (!close_document()) return;
      adopt(std::move(map));
    } catch (const std::exception& e) {
      prompts_->show_error(window_, tr("Cannot recover"), QString::fromStdString(e.what()));
    }
  }
}

}  // namespace floorcue::editor
