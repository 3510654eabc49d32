// MainWindow: menus, toolbar, shortcuts and the edit operations behind them.
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QToolBar>
#include <QUndoGroup>

#include "core/cad/cad_reader.hpp"
#include "core/map/room_segmentation.hpp"
#include "core/signs/sign_placement.hpp"
#include "editor/app/file_controller.hpp"
#include "editor/app/main_window.hpp"
#include "editor/app/recent_files.hpp"
#include "editor/app/user_prompts.hpp"
#include "editor/commands/add_remove_objects.hpp"
#include "editor/commands/change_object_class.hpp"
#include "editor/commands/replace_rooms.hpp"
#include "editor/commands/sign_commands.hpp"
#include "editor/document/map_document.hpp"
#include "editor/tools/tool_manager.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/map_view.hpp"
#include "editor/widgets/cad_import_dialog.hpp"
#include "editor/widgets/class_palette.hpp"
#include "editor/widgets/new_map_dialog.hpp"
#include "editor/widgets/room_panel.hpp"

namespace floorcue::editor {

namespace {

QAction* named(QAction* action, const char* object_name, const QList<QKeySequence>& keys = {}) {
  action->setObjectName(object_name);
  if (!keys.isEmpty()) action->setShortcuts(keys);
  return action;
}

}  // namespace

void MainWindow::create_actions() {
  create_file_menu();
  create_edit_menu();
  create_view_menu();
  create_tool_bar();
}

void MainWindow::create_file_menu() {
  QMenu* menu = menuBar()->addMenu(tr("&File"));
  named(menu->addAction(tr("&New from floor plan\u2026"), this, &MainWindow::new_from_floor_plan),
        "actionNew", {QKeySequence::New});
  QAction* from_cad =
      named(menu->addAction(tr("New from &CAD drawing\u2026"), this, &MainWindow::new_from_cad),
            "actionNewFromCad");
  from_cad->setVisible(cad_support_available());  // floorcue built without GDAL reads no drawings
  named(menu->addAction(tr("&Open\u2026"), this, &MainWindow::open_dialog), "actionOpen",
        {QKeySequence::Open});
  recent_menu_ = menu->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::rebuild_recent_menu);
  named(menu->addAction(tr("&Import MAPhisto folder\u2026"), this,
                        [this] {
                          if (const auto dir = prompts_->ask_folder(this, tr("Import MAPhisto folder"))) {
                            files_->import_maphisto(*dir);
                          }
                        }),
        "actionImportMaphisto");
  menu->addSeparator();
  save_action_ =
      named(menu->addAction(tr("&Save"), files_, &FileController::save), "actionSave", {QKeySequence::Save});
  save_as_action_ = named(menu->addAction(tr("Save &as\u2026"), files_, &FileController::save_as_dialog),
                          "actionSaveAs", {QKeySequence::SaveAs});
  export_action_ = named(
      menu->addAction(tr("&Export MAPhisto folder\u2026"), files_, &FileController::export_maphisto_dialog),
      "actionExportMaphisto");
  menu->addSeparator();
  named(menu->addAction(tr("&Quit"), this, &QWidget::close), "actionQuit", {QKeySequence::Quit});
}

void MainWindow::create_edit_menu() {
  QMenu* menu = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = named(undo_group_->createUndoAction(this), "actionUndo", {QKeySequence::Undo});
  redo_action_ = named(undo_group_->createRedoAction(this), "actionRedo",
                       {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  menu->addAction(undo_action_);
  menu->addAction(redo_action_);
  menu->addSeparator();
  delete_action_ = named(menu->addAction(tr("&Delete"), this, &MainWindow::delete_selection), "actionDelete",
                         {QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  duplicate_action_ = named(menu->addAction(tr("D&uplicate"), this, &MainWindow::duplicate_selection),
                            "actionDuplicate", {QKeySequence(Qt::CTRL | Qt::Key_D)});
  apply_class_action_ = named(
      menu->addAction(tr("Give selection the palette's &class"), this, &MainWindow::apply_class_to_selection),
      "actionApplyClass", {QKeySequence(Qt::Key_C)});
  menu->addSeparator();
  named(menu->addAction(tr("Select &all"), this, &MainWindow::select_all), "actionSelectAll",
        {QKeySequence::SelectAll});
  named(menu->addAction(tr("Cancel / deselect"), this, &MainWindow::escape), "actionEscape",
        {QKeySequence(Qt::Key_Escape)});
  menu->addSeparator();
  named(menu->addAction(tr("Room &categories\u2026"), room_panel_, &RoomPanel::edit_categories),
        "actionCategories");
  segment_action_ =
      named(menu->addAction(tr("&Segment rooms automatically"), this, &MainWindow::segment_rooms),
            "actionSegmentRooms");
  connect(room_panel_->segment_button(), &QPushButton::clicked, this, &MainWindow::segment_rooms);
  place_door_signs_action_ = named(
      menu->addAction(tr("Place &door signs"), this, &MainWindow::place_door_signs), "actionPlaceDoorSigns");
  place_door_signs_action_->setToolTip(tr("A sign beside the door of every named room that has none"));
}

void MainWindow::create_view_menu() {
  view_menu_ = menuBar()->addMenu(tr("&View"));
  named(view_menu_->addAction(tr("Zoom &in"), this, [this] { view_->zoom_by(1.25); }), "actionZoomIn",
        {QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal), QKeySequence::ZoomIn});
  named(view_menu_->addAction(tr("Zoom &out"), this, [this] { view_->zoom_by(0.8); }), "actionZoomOut",
        {QKeySequence(Qt::Key_Minus), QKeySequence::ZoomOut});
  named(view_menu_->addAction(tr("&Fit to window"), view_, &MapView::fit_to_window), "actionFit",
        {QKeySequence(Qt::Key_F), QKeySequence(Qt::CTRL | Qt::Key_0)});
  view_menu_->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view_menu_->addAction(dock->toggleViewAction());
}

void MainWindow::create_tool_bar() {
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("toolBar");
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto* group = new QActionGroup(this);
  QMenu* menu = menuBar()->addMenu(tr("&Tools"));
  for (AbstractTool* tool : tools_->tools()) {
    QAction* action = group->addAction(tool->name());
    action->setCheckable(true);
    action->setShortcut(tool->shortcut());
    action->setToolTip(tr("%1 (%2)").arg(tool->name(), tool->shortcut().toString()));
    action->setObjectName(QStringLiteral("tool") + tool->metaObject()->className());
    action->setChecked(tool == tools_->active());
    connect(action, &QAction::triggered, this, [this, tool] { tools_->set_active(tool); });
    connect(tools_, &ToolManager::activeToolChanged, action,
            [action, tool](AbstractTool* active) { action->setChecked(active == tool); });
    bar->addAction(action);
    menu->addAction(action);
  }
  bar->addSeparator();
  QAction* snap = named(bar->addAction(tr("Snap")), "actionSnap", {QKeySequence(Qt::Key_G)});
  snap->setCheckable(true);
  snap->setToolTip(tr("Snap to a grid (G)"));
  connect(snap, &QAction::toggled, this, [this](bool on) { tools_->settings().snap_to_grid = on; });
  grid_spin_ = new QDoubleSpinBox(this);
  grid_spin_->setObjectName("gridSpin");
  grid_spin_->setRange(0.01, 10);
  grid_spin_->setDecimals(2);
  grid_spin_->setSingleStep(0.05);
  grid_spin_->setSuffix(tr(" m"));
  grid_spin_->setValue(tools_->settings().grid_m);
  grid_spin_->setToolTip(tr("Grid spacing"));
  connect(grid_spin_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { tools_->settings().grid_m = v; });
  bar->addWidget(grid_spin_);
  menu->addSeparator();
  menu->addAction(snap);
  level_combo_ = new QComboBox(this);
  level_combo_->setObjectName("levelCombo");
  bar->addSeparator();
  level_combo_action_ = bar->addWidget(level_combo_);
  connect(level_combo_, &QComboBox::activated, this, [this](int index) {
    if (document() != nullptr) document()->set_level_index(index);
    view_->fit_to_window();
  });
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  for (const QString& path : RecentFiles::list()) {
    QAction* action = recent_menu_->addAction(QFileInfo(path).fileName(), this,
                                              [this, path] { open_map(path.toStdString()); });
    action->setToolTip(path);
    action->setEnabled(QFileInfo::exists(path));
  }
  if (recent_menu_->isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("Clear list"), [] { RecentFiles::clear(); });
}

void MainWindow::open_dialog() {
  const auto path =
      prompts_->ask_open_path(this, tr("Open map"), tr("floorcue maps (*.floorcue.json);;All files (*)"));
  if (path) open_map(*path);
}

void MainWindow::new_from_floor_plan() {
  NewMapDialog dialog(this);
  if (dialog.exec() == QDialog::Accepted) files_->new_from_floor_plan(dialog.request());
}

void MainWindow::new_from_cad() {
  CadImportDialog dialog(this);
  if (dialog.exec() == QDialog::Accepted && dialog.created_map()) files_->open(*dialog.created_map());
}

void MainWindow::delete_selection() {
  MapDocument* doc = document();
  if (doc != nullptr && doc->selected_sign() >= 0) {
    doc->undo_stack()->push(new RemoveSigns(doc, doc->level_index(), {doc->selected_sign()}));
    return;
  }
  if (doc == nullptr || doc->selected_objects().empty()) return;
  const std::vector<int> ids(doc->selected_objects().begin(), doc->selected_objects().end());
  doc->undo_stack()->push(new RemoveObjects(doc, doc->level_index(), ids));
}

void MainWindow::duplicate_selection() {
  MapDocument* doc = document();
  if (doc == nullptr || doc->selected_objects().empty()) return;
  // Offset the copies by one grid step (down-right on screen) so they are seen and grabbed.
  const double offset_m = tools_->settings().grid_m;
  std::vector<Object> copies;
  int next_id = doc->map().next_object_id();
  std::set<int> ids;
  for (int id : doc->selected_objects()) {
    Object copy = *doc->level().find_object(id);
    copy.id = next_id++;
    copy.rect = {copy.rect.x_min_m + offset_m, copy.rect.y_min_m - offset_m, copy.rect.x_max_m + offset_m,
                 copy.rect.y_max_m - offset_m};
    ids.insert(copy.id);
    copies.push_back(copy);
  }
  doc->undo_stack()->push(new AddObjects(doc, doc->level_index(), std::move(copies)));
  doc->set_selected_objects(ids);
}

void MainWindow::apply_class_to_selection() {
  MapDocument* doc = document();
  const std::string class_name = palette_->current_class();
  if (doc == nullptr || doc->selected_objects().empty() || doc->map().find_class(class_name) == nullptr)
    return;
  std::vector<int> ids;
  for (int id : doc->selected_objects()) {
    if (doc->level().find_object(id)->class_name != class_name) ids.push_back(id);
  }
  if (!ids.empty()) doc->undo_stack()->push(new ChangeObjectClass(doc, doc->level_index(), ids, class_name));
}

void MainWindow::select_all() {
  if (document() == nullptr) return;
  document()->set_selected_objects(scene_->objects_in(scene_->sceneRect()));
}

void MainWindow::segment_rooms() {
  MapDocument* doc = document();
  if (doc == nullptr) return;
  const Level& level = doc->level();
  if (level.floor_plan.grid.empty()) return;
  if (!level.rooms.empty() &&
      !prompts_->ask_confirm(
          this, tr("Segment rooms"),
          tr("Replace the %1 rooms of this level (names and categories included) with rooms "
             "found automatically in the floor plan? Undo brings them back.")
              .arg(level.rooms.size()))) {
    return;
  }
  std::vector<Room> rooms;
  try {
    rooms = floorcue::segment_rooms(level.floor_plan.grid).rooms;
  } catch (const std::exception& e) {
    prompts_->show_error(this, tr("Segment rooms"), QString::fromStdString(e.what()));
    return;
  }
  // Ids stay unique over the map: other levels keep theirs, new rooms come after them.
  int first_id = 1;
  for (size_t l = 0; l < doc->map().levels.size(); ++l) {
    if (static_cast<int>(l) == doc->level_index()) continue;
    for (const Room& r : doc->map().levels[l].rooms) first_id = std::max(first_id, r.id + 1);
  }
  for (size_t i = 0; i < rooms.size(); ++i) rooms[i].id = first_id + static_cast<int>(i);
  doc->undo_stack()->push(
      new ReplaceRooms(doc, doc->level_index(), std::move(rooms), tr("Segment rooms automatically")));
}

void MainWindow::place_door_signs() {
  MapDocument* doc = document();
  if (doc == nullptr || doc->level().floor_plan.grid.empty()) return;
  SignPlacement placement;
  try {
    placement = floorcue::place_door_signs(doc->map(), static_cast<size_t>(doc->level_index()));
  } catch (const std::exception& e) {
    prompts_->show_error(this, tr("Place door signs"), QString::fromStdString(e.what()));
    return;
  }
  if (!placement.placed.empty()) {
    const QString text = placement.placed.size() == 1
                             ? tr("Place 1 door sign")
                             : tr("Place %1 door signs").arg(placement.placed.size());
    doc->undo_stack()->push(new AddSigns(doc, doc->level_index(), std::move(placement.placed), text));
  }
  if (!placement.skipped.empty()) {
    QStringList skipped;
    for (const std::string& s : placement.skipped) skipped << QString::fromStdString(s);
    prompts_->show_notes(this, tr("Place door signs"),
                         tr("Rooms that got no sign:\n%1").arg(skipped.join(QLatin1Char('\n'))));
  }
}

void MainWindow::escape() {
  if (tools_->active() != nullptr && tools_->active()->cancel()) return;
  if (document() == nullptr) return;
  document()->set_selected_objects({});
  document()->set_selected_room(-1);
}

}  // namespace floorcue::editor
