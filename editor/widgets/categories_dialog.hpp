#pragma once

#include <map>
#include <string>
#include <vector>

#include <QDialog>

class QListWidget;

namespace floorcue::editor {

// Edits the room category list: add, rename (double-click), remove, reorder. Remembers
// which entry was renamed from what, so rooms can follow a renamed category.
class CategoriesDialog final : public QDialog {
  Q_OBJECT

 public:
  CategoriesDialog(const std::vector<std::string>& categories, QWidget* parent = nullptr);

  [[nodiscard]] std::vector<std::string> categories() const;
  // Old name -> new name, for the entries the user renamed.
  [[nodiscard]] std::map<std::string, std::string> renamed() const;
  // "" when the list is usable, otherwise why not (duplicate or empty names).
  [[nodiscard]] QString problem() const;

  void accept() override;

 private:
  void add();
  void remove_current();
  void move_current(int by);

  QListWidget* list_;
};

}  // namespace floorcue::editor
