#include "editor/app/user_prompts.hpp"

#include <iostream>

#include <QFileDialog>
#include <QMessageBox>

namespace floorcue::editor {

namespace {

std::optional<std::filesystem::path> path_or_none(const QString& chosen) {
  if (chosen.isEmpty()) return std::nullopt;
  return std::filesystem::path(chosen.toStdString());
}

}  // namespace

UserPrompts::SaveChoice DialogPrompts::ask_save_changes(QWidget* parent, const QString& document_name) {
  const auto answer =
      QMessageBox::warning(parent, QObject::tr("Unsaved changes"),
                           QObject::tr("%1 has unsaved changes. Save them?").arg(document_name),
                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return SaveChoice::kSave;
  if (answer == QMessageBox::Discard) return SaveChoice::kDiscard;
  return SaveChoice::kCancel;
}

bool DialogPrompts::ask_overwrite_changed(QWidget* parent, const QString& path, const QDateTime& modified) {
  const auto answer = QMessageBox::warning(
      parent, QObject::tr("File changed on disk"),
      QObject::tr("%1 was changed by another program (%2) since it was opened here.\n\n"
                  "Overwrite it with the map in the editor? The other changes would be lost.")
          .arg(path, QLocale().toString(modified, QLocale::ShortFormat)),
      QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Cancel);
  return answer == QMessageBox::Save;
}

bool DialogPrompts::ask_recover(QWidget* parent, const QString& path, const QDateTime& autosaved) {
  const auto answer = QMessageBox::question(
      parent, QObject::tr("Recover unsaved changes"),
      QObject::tr("The editor closed without saving %1. Its changes were kept automatically at %2.\n\n"
                  "Recover them? (No deletes the kept copy.)")
          .arg(path, QLocale().toString(autosaved, QLocale::ShortFormat)),
      QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
  return answer == QMessageBox::Yes;
}

bool DialogPrompts::ask_confirm(QWidget* parent, const QString& title, const QString& question) {
  return QMessageBox::question(parent, title, question, QMessageBox::Yes | QMessageBox::No,
                               QMessageBox::No) == QMessageBox::Yes;
}

void DialogPrompts::show_error(QWidget* parent, const QString& title, const QString& message) {
  QMessageBox::critical(parent, title, message);
}

void DialogPrompts::show_notes(QWidget* parent, const QString& title, const QString& message) {
  QMessageBox::information(parent, title, message);
}

std::optional<std::filesystem::path> DialogPrompts::ask_open_path(QWidget* parent, const QString& title,
                                                                  const QString& filter) {
  return path_or_none(QFileDialog::getOpenFileName(parent, title, {}, filter));
}

std::optional<std::filesystem::path> DialogPrompts::ask_save_path(QWidget* parent, const QString& title,
                                                                  const QString& suggested,
                                                                  const QString& filter) {
  return path_or_none(QFileDialog::getSaveFileName(parent, title, suggested, filter));
}

std::optional<std::filesystem::path> DialogPrompts::ask_folder(QWidget* parent, const QString& title) {
  return path_or_none(QFileDialog::getExistingDirectory(parent, title));
}

void ConsolePrompts::show_error(QWidget* /*parent*/, const QString& title, const QString& message) {
  std::cerr << "floorcue-editor: " << title.toStdString() << ": " << message.toStdString() << "\n";
}

void ConsolePrompts::show_notes(QWidget* /*parent*/, const QString& title, const QString& message) {
  std::cerr << "floorcue-editor: " << title.toStdString() << ":\n" << message.toStdString() << "\n";
}

}  // namespace floorcue::editor
