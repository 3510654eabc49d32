#pragma once

#include <filesystem>
#include <optional>

#include <QDialog>

#include "core/cad/cad_import.hpp"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTreeWidget;

namespace floorcue::editor {

// File > New from CAD drawing (issue 11): a .dxf / .dwg / .svg, its layers as `floorcue cad
// layers` lists them (core's layers_json, with entity counts) with wall / door / label check
// boxes defaulted by the same layer patterns as the CLI, resolution and units, and a preview
// of the rasterized floor plan. accept() makes the map as `floorcue new PLAN.dxf -o MAP` does
// (core's new_map_from_cad, then save_map_and_floor_plans) and created_map() names it; an
// import error is shown in the dialog, which stays open. Only offered when
// cad_support_available().
class CadImportDialog final : public QDialog {
  Q_OBJECT

 public:
  explicit CadImportDialog(QWidget* parent = nullptr);

  // Reads the drawing and lists its layers (errors are shown in the dialog).
  void set_drawing(const std::filesystem::path& drawing);
  void set_output(const std::filesystem::path& map_path);
  // The options the dialog's fields say (layers: the checked ones, by exact name).
  [[nodiscard]] CadImportOptions options() const;
  // Rasterizes with options() and shows the floor plan; false (message shown) on an error.
  bool update_preview();
  [[nodiscard]] const std::optional<std::filesystem::path>& created_map() const { return created_; }
  void accept() override;

 private:
  void browse_drawing();
  void browse_output();
  void show_problem(const QString& text);

  QLineEdit* drawing_edit_;
  QLineEdit* output_edit_;
  QDoubleSpinBox* resolution_;
  QComboBox* units_;
  QTreeWidget* layers_;
  QLabel* preview_;
  QLabel* message_;
  QDialogButtonBox* buttons_;
  std::optional<CadDrawing> drawing_;
  std::optional<std::filesystem::path> created_;
};

}  // namespace floorcue::editor
