#include "editor/app/main_window.hpp"

#include <QCloseEvent>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QUndoGroup>
#include <QUndoView>

#include "editor/app/file_controller.hpp"
#include "editor/app/user_prompts.hpp"
#include "editor/document/lint_runner.hpp"
#include "editor/document/map_document.hpp"
#include "editor/document/visibility_runner.hpp"
#include "editor/tools/see_from_here_tool.hpp"
#include "editor/tools/tool_manager.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/map_view.hpp"
#include "editor/widgets/class_palette.hpp"
#include "editor/widgets/lint_panel.hpp"
#include "editor/widgets/object_list.hpp"
#include "editor/widgets/preview_panel.hpp"
#include "editor/widgets/room_panel.hpp"
#include "editor/widgets/sign_panel.hpp"
#include "editor/widgets/visibility_panel.hpp"

namespace floorcue::editor {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      prompts_(std::make_unique<DialogPrompts>()),
      files_(new FileController(this, prompts_.get(), this)),
      tools_(new ToolManager(this)),
      lint_(new LintRunner(this)),
      visibility_(new VisibilityRunner(this)),
      view_(new MapView(this)),
      undo_group_(new QUndoGroup(this)) {
  setObjectName("mainWindow");
  view_->setObjectName("mapView");
  setCentralWidget(view_);
  create_docks();
  create_actions();
  create_status_bar();
  connect(files_, &FileController::documentChanged, this, &MainWindow::on_document_changed);
  connect(files_, &FileController::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  connect(tools_, &ToolManager::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  connect(palette_, &ClassPalette::currentClassChanged, this,
          [this](const std::string& name) { tools_->settings().current_class = name; });
  connect(object_list_, &ObjectList::frameRequested, view_, &MapView::frame);
  connect(lint_panel_, &LintPanel::frameRequested, view_, &MapView::frame);
  connect_visibility();
  room_panel_->set_segmentation_available(true);
  on_document_changed(nullptr);
  resize(1280, 820);
}

MainWindow::~MainWindow() {
  // The tools, view and panels refer to the scene and the document: detach them all, as for a
  // closed document, while both still exist. The scene member is destroyed before the document
  // (its FileController is a child widget, deleted after the members), and the document's undo
  // stack signals while it is destroyed, so a panel left connected would reach a deleted scene
  // (ASan caught VisibilityPanel::refresh_from_here doing so).
  on_document_changed(nullptr);
}

MapDocument* MainWindow::document() const { return files_->document(); }

void MainWindow::set_prompts(std::unique_ptr<UserPrompts> prompts) {
  prompts_ = std::move(prompts);
  files_->set_prompts(prompts_.get());
}

bool MainWindow::open_map(const std::filesystem::path& path) { return files_->open(path); }

void MainWindow::create_docks() {
  const auto dock = [this](const QString& title, const QString& name, QWidget* content,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  palette_ = new ClassPalette(this);
  room_panel_ = new RoomPanel(this);
  object_list_ = new ObjectList(this);
  sign_panel_ = new SignPanel(this);
  lint_panel_ = new LintPanel(lint_, this);
  visibility_panel_ = new VisibilityPanel(visibility_, this);
  preview_panel_ = new PreviewPanel(this);
  history_ = new QUndoView(undo_group_, this);
  history_->setObjectName("undoHistory");
  history_->setEmptyLabel(tr("<opened>"));
  dock(tr("Classes"), "classesDock", palette_, Qt::LeftDockWidgetArea);
  QDockWidget* rooms = dock(tr("Rooms"), "roomsDock", room_panel_, Qt::RightDockWidgetArea);
  QDockWidget* objects = dock(tr("Objects"), "objectsDock", object_list_, Qt::RightDockWidgetArea);
  QDockWidget* history = dock(tr("History"), "historyDock", history_, Qt::LeftDockWidgetArea);
  QDockWidget* lint = dock(tr("Lint"), "lintDock", lint_panel_, Qt::BottomDockWidgetArea);
  // Their forms are tall: scrolled, so that they do not set the window's minimum height.
  const auto scrolled = [this](QWidget* panel) {
    auto* area = new QScrollArea(this);
    area->setWidget(panel);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
  };
  QDockWidget* preview =
      dock(tr("Localization preview"), "previewDock", scrolled(preview_panel_), Qt::BottomDockWidgetArea);
  tabifyDockWidget(lint, preview);
  lint->raise();
  QDockWidget* visibility =
      dock(tr("Visibility"), "visibilityDock", scrolled(visibility_panel_), Qt::RightDockWidgetArea);
  tabifyDockWidget(rooms, objects);
  tabifyDockWidget(objects, visibility);
  signs_dock_ = dock(tr("Sign"), "signDock", sign_panel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(rooms, signs_dock_);
  rooms->raise();
  resizeDocks({rooms}, {300}, Qt::Horizontal);
  (void)history;
}

void MainWindow::connect_visibility() {
  AbstractTool* select = tools_->tools().front();
  for (AbstractTool* tool : tools_->tools()) {
    auto* see = qobject_cast<SeeFromHereTool*>(tool);
    if (see == nullptr) continue;
    connect(see, &SeeFromHereTool::pointPicked, visibility_panel_, &VisibilityPanel::show_from);
    QPushButton* button = visibility_panel_->see_from_here_button();
    connect(button, &QPushButton::clicked, this,
            [this, see, select](bool on) { tools_->set_active(on ? see : select); });
    connect(tools_, &ToolManager::activeToolChanged, button,
            [button, see](AbstractTool* active) { button->setChecked(active == see); });
  }
}

void MainWindow::create_status_bar() {
  cursor_label_ = new QLabel(this);
  cursor_label_->setObjectName("cursorLabel");
  cursor_label_->setMinimumWidth(420);
  zoom_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(cursor_label_);
  statusBar()->addPermanentWidget(zoom_label_);
  connect(view_, &MapView::cursorMoved, this, &MainWindow::show_cursor);
  connect(view_, &MapView::cursorLeft, cursor_label_, &QLabel::clear);
  connect(view_, &MapView::zoomChanged, this,
          [this](double ppm) { zoom_label_->setText(tr("%1 px/m").arg(ppm, 0, 'f', ppm < 10 ? 1 : 0)); });
}

void MainWindow::show_cursor(const Point2& world) {
  const MapDocument* doc = document();
  if (doc == nullptr) return;
  QString text = tr("x %1 m  y %2 m").arg(world.x(), 0, 'f', 2).arg(world.y(), 0, 'f', 2);
  const OccupancyGrid& grid = doc->level().floor_plan.grid;
  if (!grid.empty()) {
    const Eigen::Vector2i cell = grid.world_to_cell(world);
    text += grid.contains(cell.x(), cell.y()) ? tr("   cell (%1, %2)").arg(cell.x()).arg(cell.y())
                                              : tr("   outside the floor plan");
  }
  if (const Room* room = doc->level().find_room(scene_->room_at(world))) {
    text += tr("   room %1").arg(room->id);
    if (!room->name.empty())
      text += QStringLiteral(" \u201c%1\u201d").arg(QString::fromStdString(room->name));
    if (!room->category.empty()) text += QStringLiteral(" (%1)").arg(QString::fromStdString(room->category));
  }
  cursor_label_->setText(text);
}

void MainWindow::on_document_changed(MapDocument* document) {
  tools_->set_context(nullptr, nullptr, view_);
  std::unique_ptr<MapScene> old_scene = std::move(scene_);
  if (document != nullptr) {
    scene_ = std::make_unique<MapScene>(document);
    undo_group_->addStack(document->undo_stack());
    undo_group_->setActiveStack(document->undo_stack());
    connect(document, &MapDocument::modifiedChanged, this, &MainWindow::update_title);
    connect(document, &MapDocument::pathChanged, this, &MainWindow::update_title);
    connect(document, &MapDocument::selectionChanged, this, &MainWindow::update_actions);
    // A sign clicked in the map shows its properties, wherever the docks were.
    connect(document, &MapDocument::selectionChanged, this, [this, document] {
      if (document->selected_sign() >= 0) signs_dock_->raise();
    });
  }
  view_->set_map_scene(scene_.get());
  palette_->set_document(document, scene_.get());
  room_panel_->set_document(document);
  object_list_->set_document(document);
  sign_panel_->set_document(document);
  lint_panel_->set_document(document);
  lint_->set_document(document);
  visibility_panel_->set_document(document, scene_.get());
  visibility_->set_document(document);
  preview_panel_->set_document(document, scene_.get());
  tools_->settings().current_class = palette_->current_class();
  if (document != nullptr) tools_->set_context(document, scene_.get(), view_);
  level_combo_->clear();
  if (document != nullptr) {
    for (const Level& l : document->map().levels) {
      level_combo_->addItem(l.name.empty() ? tr("Level %1").arg(QString::fromStdString(l.id))
                                           : QString::fromStdString(l.name));
    }
  }
  level_combo_action_->setVisible(level_combo_->count() > 1);
  update_title();
  update_actions();
}

namespace {

// Runs the event loop until `idle` says so or `timeout_ms` passed; returns idle().
template <typename Runner>
bool wait_until_idle(const Runner& runner, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (!runner.idle() && clock.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  QCoreApplication::processEvents();
  return runner.idle();
}

}  // namespace

bool MainWindow::wait_for_lint(int timeout_ms) { return wait_until_idle(*lint_, timeout_ms); }

bool MainWindow::wait_for_visibility(int timeout_ms) { return wait_until_idle(*visibility_, timeout_ms); }

void MainWindow::update_title() {
  const MapDocument* doc = document();
  setWindowTitle(doc == nullptr
                     ? QStringLiteral("floorcue-editor")
                     : QStringLiteral("%1[*] \u2014 floorcue-editor").arg(files_->document_name()));
  setWindowModified(doc != nullptr && doc->is_modified());
}

void MainWindow::update_actions() {
  const MapDocument* doc = document();
  const bool has_selection = doc != nullptr && !doc->selected_objects().empty();
  save_action_->setEnabled(doc != nullptr);
  save_as_action_->setEnabled(doc != nullptr);
  export_action_->setEnabled(doc != nullptr);
  segment_action_->setEnabled(doc != nullptr && !doc->level().floor_plan.grid.empty());
  place_door_signs_action_->setEnabled(doc != nullptr && !doc->level().floor_plan.grid.empty());
  delete_action_->setEnabled(has_selection || (doc != nullptr && doc->selected_sign() >= 0));
  duplicate_action_->setEnabled(has_selection);
  apply_class_action_->setEnabled(has_selection);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (files_->close_document()) {
    event->accept();
  } else {
    event->ignore();
  }
}

}  // namespace floorcue::editor
