#pragma once

#include <filesystem>
#include <memory>

#include <QMainWindow>

#include "core/map/geometry.hpp"

class QAction;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QUndoGroup;
class QUndoView;

namespace floorcue::editor {

class ClassPalette;
class FileController;
class LintPanel;
class LintRunner;
class MapDocument;
class MapScene;
class MapView;
class ObjectList;
class RoomPanel;
class SignPanel;
class ToolManager;
class UserPrompts;
class PreviewPanel;
class VisibilityPanel;
class VisibilityRunner;

// The editor window: the map view in the middle, the class palette, rooms, objects and undo
// history in docks, the tools in a toolbar. It wires widgets to the current document; the
// work itself is done by the document, the commands, the tools and the FileController.
class MainWindow final : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] FileController* files() const { return files_; }
  [[nodiscard]] MapDocument* document() const;
  [[nodiscard]] MapView* view() const { return view_; }
  [[nodiscard]] MapScene* scene() const { return scene_.get(); }
  [[nodiscard]] ToolManager* tools() const { return tools_; }
  [[nodiscard]] ClassPalette* palette() const { return palette_; }
  [[nodiscard]] RoomPanel* room_panel() const { return room_panel_; }
  [[nodiscard]] ObjectList* object_list() const { return object_list_; }
  [[nodiscard]] SignPanel* sign_panel() const { return sign_panel_; }
  [[nodiscard]] LintRunner* lint_runner() const { return lint_; }
  [[nodiscard]] LintPanel* lint_panel() const { return lint_panel_; }
  [[nodiscard]] VisibilityRunner* visibility_runner() const { return visibility_; }
  [[nodiscard]] VisibilityPanel* visibility_panel() const { return visibility_panel_; }
  [[nodiscard]] PreviewPanel* preview_panel() const { return preview_panel_; }
  // Runs the event loop until the lint of the current map is done (or `timeout_ms` passed).
  bool wait_for_lint(int timeout_ms);
  // The same for the visibility map of the current level.
  bool wait_for_visibility(int timeout_ms);
  // Replaces how the window asks the user things (tests answer with a script).
  void set_prompts(std::unique_ptr<UserPrompts> prompts);

  bool open_map(const std::filesystem::path& path);

  // Edit operations on the current selection (also bound to menu actions and shortcuts).
  void delete_selection();
  void duplicate_selection();
  void apply_class_to_selection();
  void select_all();
  void escape();
  // Replaces the level's rooms with automatic ones (core/map/room_segmentation), undoably.
  void segment_rooms();
  // A door sign for every named room of the level that has none (core/signs/sign_placement),
  // all in one undo step; says which rooms got none and why.
  void place_door_signs();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void create_docks();
  void create_actions();
  void create_file_menu();
  void create_edit_menu();
  void create_view_menu();
  void create_tool_bar();
  void create_status_bar();
  void connect_visibility();
  void rebuild_recent_menu();
  void on_document_changed(MapDocument* document);
  void update_title();
  void update_actions();
  void show_cursor(const Point2& world);
  void new_from_floor_plan();
  void new_from_cad();
  void open_dialog();

  std::unique_ptr<UserPrompts> prompts_;
  FileController* files_;
  ToolManager* tools_;
  LintRunner* lint_;
  VisibilityRunner* visibility_;
  MapView* view_;
  std::unique_ptr<MapScene> scene_;
  ClassPalette* palette_ = nullptr;
  RoomPanel* room_panel_ = nullptr;
  ObjectList* object_list_ = nullptr;
  SignPanel* sign_panel_ = nullptr;
  QDockWidget* signs_dock_ = nullptr;
  LintPanel* lint_panel_ = nullptr;
  VisibilityPanel* visibility_panel_ = nullptr;
  PreviewPanel* preview_panel_ = nullptr;
  QUndoView* history_ = nullptr;
  QUndoGroup* undo_group_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QComboBox* level_combo_ = nullptr;
  QAction* level_combo_action_ = nullptr;
  QDoubleSpinBox* grid_spin_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* zoom_label_ = nullptr;
  QAction* undo_action_ = nullptr;
  QAction* redo_action_ = nullptr;
  QAction* save_action_ = nullptr;
  QAction* save_as_action_ = nullptr;
  QAction* export_action_ = nullptr;
  QAction* segment_action_ = nullptr;
  QAction* place_door_signs_action_ = nullptr;
  QAction* delete_action_ = nullptr;
  QAction* duplicate_action_ = nullptr;
  QAction* apply_class_action_ = nullptr;
};

}  // namespace floorcue::editor
