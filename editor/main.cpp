// floorcue-editor [MAP] [--screenshot OUT.png ...]: the semantic map editor.
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QDoubleSpinBox>

#include "core/common/error.hpp"
#include "editor/app/file_controller.hpp"
#include "editor/app/main_window.hpp"
#include "editor/app/screenshot.hpp"
#include "editor/app/user_prompts.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_view.hpp"
#include "editor/widgets/preview_panel.hpp"
#include "editor/widgets/visibility_panel.hpp"

namespace {

// A screenshot (or --help) needs no display: use Qt's offscreen platform unless the user
// chose one.
void prefer_offscreen_without_window(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const bool no_window = std::strncmp(argv[i], "--screenshot", 12) == 0 ||
                           std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0 ||
                           std::strcmp(argv[i], "--version") == 0;
    if (no_window && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  }
}

QSize parse_size(const QString& text) {
  const QStringList parts = text.split('x');
  bool ok_w = false;
  bool ok_h = false;
  const QSize size = parts.size() == 2 ? QSize(parts[0].toInt(&ok_w), parts[1].toInt(&ok_h)) : QSize();
  return ok_w && ok_h && size.width() > 0 && size.height() > 0 ? size : QSize();
}

// --visibility CLASS, --see-from X,Y, --preview SECONDS: the Visibility and Localization preview
// docks in use. False (message on stderr) for a bad value.
bool show_visibility_and_preview(floorcue::editor::MainWindow& window, const QCommandLineParser& args) {
  using floorcue::editor::PreviewPanel;
  using floorcue::editor::VisibilityPanel;
  const auto raise = [&window](const char* dock) {
    if (auto* d = window.findChild<QDockWidget*>(dock)) d->raise();
  };
  if (args.isSet("visibility") || args.isSet("see-from")) {
    raise("visibilityDock");
    window.wait_for_visibility(600000);
    VisibilityPanel* panel = window.visibility_panel();
    if (args.isSet("visibility")) {
      panel->set_current_class(args.value("visibility").toStdString());
      if (panel->current_class() != args.value("visibility").toStdString()) {
        std::cerr << "floorcue-editor: --visibility: no modelled class "
                  << args.value("visibility").toStdString() << "\n";
        return false;
      }
      panel->set_overlay_shown(true);
    }
    if (args.isSet("see-from")) {
      const QStringList xy = args.value("see-from").split(',');
      bool ok_x = false;
      bool ok_y = false;
      const double x = xy.size() == 2 ? xy[0].toDouble(&ok_x) : 0.0;
      const double y = xy.size() == 2 ? xy[1].toDouble(&ok_y) : 0.0;
      if (!ok_x || !ok_y) {
        std::cerr << "floorcue-editor: --see-from wants X,Y in metres\n";
        return false;
      }
      panel->show_from({x, y});
    }
  }
  if (args.isSet("preview")) {
    bool ok = false;
    const double seconds = args.value("preview").toDouble(&ok);
    if (!ok || seconds <= 0) {
      std::cerr << "floorcue-editor: --preview wants a number of seconds\n";
      return false;
    }
    raise("previewDock");
    if (auto* dock = window.findChild<QDockWidget*>("previewDock"))
      window.resizeDocks({dock}, {280}, Qt::Vertical);  // room for the whole result table
    PreviewPanel* panel = window.preview_panel();
    panel->findChild<QDoubleSpinBox*>("previewSeconds")->setValue(seconds);
    panel->run();
    while (panel->runner()->running()) QApplication::processEvents(QEventLoop::AllEvents, 50);
    window.view()->fit_to_window();  // the taller dock left less room for the map
  }
  return true;
}

int screenshot(floorcue::editor::MainWindow& window, const QCommandLineParser& args) {
  const QSize size = parse_size(args.value("size"));
  if (!size.isValid()) {
    std::cerr << "floorcue-editor: --size must be WIDTHxHEIGHT, got " << args.value("size").toStdString()
              << "\n";
    return 2;
  }
  window.resize(size);
  window.show();
  QApplication::processEvents();
  if (floorcue::editor::MapDocument* doc = window.document()) {
    if (args.isSet("select-room")) doc->set_selected_room(args.value("select-room").toInt());
    if (args.isSet("select-object")) doc->set_selected_objects({args.value("select-object").toInt()});
    if (args.isSet("select-sign")) doc->set_selected_sign(args.value("select-sign").toInt());
  }
  window.view()->fit_to_window();
  window.wait_for_lint(60000);  // show the findings of the map, not "Linting…"
  if (!show_visibility_and_preview(window, args)) return 2;
  try {
    floorcue::editor::save_screenshot(window, args.value("screenshot").toStdString());
  } catch (const floorcue::Error& e) {
    std::cerr << "floorcue-editor: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  prefer_offscreen_without_window(argc, argv);
  QApplication app(argc, argv);
  QApplication::setApplicationName("floorcue-editor");
  QApplication::setOrganizationName("floorcue");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser args;
  args.setApplicationDescription(
      "Edit abstract semantic maps (rooms and object rectangles over a floor plan).");
  args.addHelpOption();
  args.addVersionOption();
  args.addPositionalArgument("MAP", "A NAME.floorcue.json map to open.", "[MAP]");
  args.addOption({"screenshot", "Load MAP, render the window offscreen to OUT.png and exit.", "OUT.png"});
  args.addOption({"size", "Window size for --screenshot (default 1400x900).", "WxH", "1400x900"});
  args.addOption({"select-room", "With --screenshot: select this room id first.", "ID"});
  args.addOption({"select-object", "With --screenshot: select this object id first.", "ID"});
  args.addOption({"select-sign", "With --screenshot: select this sign id first.", "ID"});
  args.addOption(
      {"visibility", "With --screenshot: show the Visibility dock's heat map of this class.", "CLASS"});
  args.addOption({"see-from", "With --screenshot: the objects and rays visible from this point.", "X,Y"});
  args.addOption({"preview", "With --screenshot: a localization preview on a simulated route of this length.",
                  "SECONDS"});
  args.process(app);
  if (args.positionalArguments().size() > 1) {
    std::cerr << "floorcue-editor: at most one MAP\n";
    return 2;
  }
  const bool shot = args.isSet("screenshot");

  floorcue::editor::MainWindow window;
  if (shot) window.set_prompts(std::make_unique<floorcue::editor::ConsolePrompts>());
  if (!args.positionalArguments().isEmpty()) {
    const bool opened = window.open_map(args.positionalArguments().front().toStdString());
    if (!opened && shot) return 2;  // the error is on stderr
  }
  if (shot) return screenshot(window, args);
  window.show();
  if (window.document() == nullptr) window.files()->offer_untitled_recovery();
  return QApplication::exec();
}
