#pragma once

#include <QDialog>

#include "editor/document/new_map.hpp"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace floorcue::editor {

// Asks for a floor plan: a map_server YAML (which says everything), or an image plus its
// resolution and origin.
class NewMapDialog final : public QDialog {
  Q_OBJECT

 public:
  explicit NewMapDialog(QWidget* parent = nullptr);
  [[nodiscard]] NewMapRequest request() const;

 private:
  void browse();
  void update_fields();

  QLineEdit* path_;
  QDoubleSpinBox* resolution_;
  QDoubleSpinBox* origin_x_;
  QDoubleSpinBox* origin_y_;
  QLabel* hint_;
};

}  // namespace floorcue::editor
