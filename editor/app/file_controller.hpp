#pragma once

#include <filesystem>
#include <memory>

#include <QObject>

#include "editor/document/autosave.hpp"
#include "editor/document/new_map.hpp"

class QWidget;

namespace floorcue {
struct SemanticMap;
}

namespace floorcue::editor {

class MapDocument;
class UserPrompts;

// Opening, saving and closing maps, with every safety the user should not have to think
// about: a malformed file is reported and changes nothing; unsaved changes are never dropped
// without asking; a file changed on disk since it was read is never overwritten without
// asking; unsaved work is autosaved and offered back after a crash.
class FileController final : public QObject {
  Q_OBJECT

 public:
  FileController(QWidget* window, UserPrompts* prompts, QObject* parent = nullptr);
  ~FileController() override;

  [[nodiscard]] MapDocument* document() const { return document_.get(); }
  [[nodiscard]] Autosave* autosave() { return &autosave_; }
  [[nodiscard]] QString document_name() const;
  void set_prompts(UserPrompts* prompts) { prompts_ = prompts; }

  // Each returns true when it did what was asked; false when it failed (the user was told
  // why) or the user cancelled.
  bool open(const std::filesystem::path& path);
  bool new_from_floor_plan(const NewMapRequest& request);
  // A MAPhisto / hsmcl folder (or its floor.config) becomes an untitled, unsaved map; the
  // importer's warnings are shown. open() does this too when given such a path.
  bool import_maphisto(const std::filesystem::path& path);
  // Writes the current level as a MAPhisto folder (asks before replacing a floor.config).
  bool export_maphisto(const std::filesystem::path& dir);
  bool export_maphisto_dialog();
  bool save();
  bool save_as(const std::filesystem::path& path);
  bool save_as_dialog();
  // Asks about unsaved changes; false = the user chose to stay.
  bool close_document();
  // Offers the kept copies of maps that were never saved (called once at start-up).
  void offer_untitled_recovery();

  // A map that was imported (MAPhisto) or made here: installed as unsaved, untitled.
  void adopt(SemanticMap map);

 Q_SIGNALS:
  void documentChanged(MapDocument* document);
  void statusMessage(const QString& text);

 private:
  void install(std::unique_ptr<MapDocument> document);
  bool write(const std::filesystem::path& path);

  QWidget* window_;
  UserPrompts* prompts_;
  std::unique_ptr<MapDocument> document_;
  Autosave autosave_;
};

}  // namespace floorcue::editor
