#pragma once

#include <filesystem>
#include <optional>

#include <QDateTime>
#include <QString>

class QWidget;

namespace floorcue::editor {

// Every question the editor asks the user, behind one interface: the editor uses message
// boxes and file dialogs, tests answer with a script.
class UserPrompts {
 public:
  enum class SaveChoice { kSave, kDiscard, kCancel };

  UserPrompts() = default;
  UserPrompts(const UserPrompts&) = delete;
  UserPrompts& operator=(const UserPrompts&) = delete;
  virtual ~UserPrompts() = default;

  // "The map has unsaved changes": save them, throw them away, or go back.
  virtual SaveChoice ask_save_changes(QWidget* parent, const QString& document_name) = 0;
  // The file changed on disk since it was opened or saved: overwrite it anyway?
  virtual bool ask_overwrite_changed(QWidget* parent, const QString& path, const QDateTime& modified) = 0;
  // Unsaved work of this map survived a crash: restore it?
  virtual bool ask_recover(QWidget* parent, const QString& path, const QDateTime& autosaved) = 0;
  // A yes/no question about an operation that replaces something (default: no).
  virtual bool ask_confirm(QWidget* parent, const QString& title, const QString& question) = 0;
  virtual void show_error(QWidget* parent, const QString& title, const QString& message) = 0;
  virtual void show_notes(QWidget* parent, const QString& title, const QString& message) = 0;
  // File dialogs; nullopt = cancelled.
  virtual std::optional<std::filesystem::path> ask_open_path(QWidget* parent, const QString& title,
                                                             const QString& filter) = 0;
  virtual std::optional<std::filesystem::path> ask_save_path(QWidget* parent, const QString& title,
                                                             const QString& suggested,
                                                             const QString& filter) = 0;
  virtual std::optional<std::filesystem::path> ask_folder(QWidget* parent, const QString& title) = 0;
};

// QMessageBox and QFileDialog.
class DialogPrompts final : public UserPrompts {
 public:
  SaveChoice ask_save_changes(QWidget* parent, const QString& document_name) override;
  bool ask_overwrite_changed(QWidget* parent, const QString& path, const QDateTime& modified) override;
  bool ask_recover(QWidget* parent, const QString& path, const QDateTime& autosaved) override;
  bool ask_confirm(QWidget* parent, const QString& title, const QString& question) override;
  void show_error(QWidget* parent, const QString& title, const QString& message) override;
  void show_notes(QWidget* parent, const QString& title, const QString& message) override;
  std::optional<std::filesystem::path> ask_open_path(QWidget* parent, const QString& title,
                                                     const QString& filter) override;
  std::optional<std::filesystem::path> ask_save_path(QWidget* parent, const QString& title,
                                                     const QString& suggested,
                                                     const QString& filter) override;
  std::optional<std::filesystem::path> ask_folder(QWidget* parent, const QString& title) override;
};

// For runs without a user (--screenshot): errors go to stderr, questions get the answer that
// changes nothing (do not recover, do not overwrite, discard nothing but the window).
class ConsolePrompts final : public UserPrompts {
 public:
  SaveChoice ask_save_changes(QWidget*, const QString&) override { return SaveChoice::kDiscard; }
  bool ask_overwrite_changed(QWidget*, const QString&, const QDateTime&) override { return false; }
  bool ask_recover(QWidget*, const QString&, const QDateTime&) override { return false; }
  bool ask_confirm(QWidget*, const QString&, const QString&) override { return false; }
  void show_error(QWidget* parent, const QString& title, const QString& message) override;
  void show_notes(QWidget* parent, const QString& title, const QString& message) override;
  std::optional<std::filesystem::path> ask_open_path(QWidget*, const QString&, const QString&) override {
    return std::nullopt;
  }
  std::optional<std::filesystem::path> ask_save_path(QWidget*, const QString&, const QString&,
                                                     const QString&) override {
    return std::nullopt;
  }
  std::optional<std::filesystem::path> ask_folder(QWidget*, const QString&) override { return std::nullopt; }
};

}  // namespace floorcue::editor
