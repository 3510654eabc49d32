// File > New from CAD drawing (issue 11): layers listed with the CLI's default roles, units and
// resolution, a preview, and OK making the map `floorcue new PLAN.svg` makes.
#include <cmath>
#include <cstdlib>
#include <vector>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTreeWidget>

#include "core/cad/cad_flags.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/formats/formats_plugin.hpp"
#include "core/map/native_format.hpp"
#include "editor/widgets/cad_import_dialog.hpp"
#include "editor_test_support.hpp"
#include "tests/support/test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

namespace {
fs::path plan_svg() { return fs::path(FLOORCUE_TEST_DATA_DIR) / "cad" / "plan.svg"; }

// Equal up to the 1e-6 m that writing the map file rounds coordinates to.
bool same_region(const Polygon& a, const Polygon& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if ((a[i] - b[i]).cwiseAbs().maxCoeff() > 1e-6) return false;
  }
  return true;
}

// docs/editor.md: the dialog's map (read back from its file) has the rooms and objects
// `new_map_from_cad` makes, element for element (id, name, category and region; id, class and
// rectangle).
void expect_same_rooms_and_objects(const Level& got, const Level& want) {
  QCOMPARE(got.rooms.size(), want.rooms.size());
  for (size_t i = 0; i < want.rooms.size(); ++i) {
    const Room& g = got.rooms[i];
    const Room& w = want.rooms[i];
    QVERIFY2(g.id == w.id && g.name == w.name && g.category == w.category && same_region(g.region, w.region),
             qPrintable(QString("room %1 (%2) differs from the CLI's room %3 (%4)")
                            .arg(got.rooms[i].id)
                            .arg(QString::fromStdString(got.rooms[i].name))
                            .arg(want.rooms[i].id)
                            .arg(QString::fromStdString(want.rooms[i].name))));
  }
  QCOMPARE(got.objects.size(), want.objects.size());
  for (size_t i = 0; i < want.objects.size(); ++i) {
    const Object& g = got.objects[i];
    const Object& w = want.objects[i];
    const Polygon corners_g{{g.rect.x_min_m, g.rect.y_min_m}, {g.rect.x_max_m, g.rect.y_max_m}};
    const Polygon corners_w{{w.rect.x_min_m, w.rect.y_min_m}, {w.rect.x_max_m, w.rect.y_max_m}};
    QVERIFY2(g.id == w.id && g.class_name == w.class_name && same_region(corners_g, corners_w),
             qPrintable(QString("object %1 (%2) differs from the CLI's")
                            .arg(got.objects[i].id)
                            .arg(QString::fromStdString(got.objects[i].class_name))));
  }
}
}  // namespace

class TestCadImport : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    // This test program is not beside build/lib/floorcue/ as the programs are (the plugin is
    // looked for only there, core/formats/formats_plugin.hpp): it names the one the build's
    // editor loads. A plugin that does not load fails the test rather than skipping it.
    qputenv("FLOORCUE_FORMATS_PLUGIN",
            QByteArray::fromStdString(formats_plugin_beside(FLOORCUE_EDITOR_BINARY).string()));
    QVERIFY2(formats_plugin() != nullptr, formats_plugin_status().c_str());
    if (!cad_support_available()) QSKIP("floorcue was built without GDAL: no CAD import");
  }

  void theActionIsOfferedWithCadSupport() {
    MainWindow window;
    auto* action = window.findChild<QAction*>("actionNewFromCad");
    QVERIFY(action != nullptr);
    QVERIFY(action->isVisible());
  }

  void layersUnitsPreviewAndOkMakeTheMapTheCliMakes() {
    QTemporaryDir dir;
    CadImportDialog dialog;
    dialog.set_drawing(plan_svg());
    auto* layers = dialog.findChild<QTreeWidget*>("cadLayers");
    QCOMPARE(layers->topLevelItemCount(), 3);  // A-AREA-IDEN, A-FURN, A-WALL (sorted by name)
    const auto row = [&](const QString& name) {
      for (int i = 0; i < layers->topLevelItemCount(); ++i) {
        if (layers->topLevelItem(i)->text(0) == name) return layers->topLevelItem(i);
      }
      return static_cast<QTreeWidgetItem*>(nullptr);
    };
    QVERIFY(row("A-WALL") && row("A-FURN") && row("A-AREA-IDEN"));
    QCOMPARE(row("A-WALL")->text(1), QString("4"));
    QCOMPARE(row("A-WALL")->checkState(2), Qt::Checked);
    QCOMPARE(row("A-AREA-IDEN")->checkState(4), Qt::Checked);
    QCOMPARE(row("A-FURN")->checkState(2), Qt::Unchecked);
    // SVG has no unit (docs/cad-import.md): with "auto" the dialog shows the import's error, which
    // says why and what to choose.
    auto* message = dialog.findChild<QLabel*>("cadMessage");
    QVERIFY2(message->text().contains("cannot tell the drawing's unit: it has no $INSUNITS"),
             qPrintable(message->text()));
    QVERIFY2(message->text().contains("--units mm|cm|dm|m|in|ft"), qPrintable(message->text()));
    QVERIFY(dialog.findChild<QLabel*>("cadPreview")->pixmap().isNull());

    dialog.findChild<QComboBox*>("cadUnits")->setCurrentText("cm");
    dialog.findChild<QDoubleSpinBox*>("cadResolution")->setValue(0.1);
    QVERIFY(dialog.update_preview());
    QVERIFY(!dialog.findChild<QLabel*>("cadPreview")->pixmap().isNull());
    // The error is gone; the summary of tests/core/cad/test_cad_reader.cpp's two rooms instead.
    QCOMPARE(message->text(), QString("2 rooms, 0 doors, units cm (--units)"));

    const fs::path out = fs::path(dir.path().toStdString()) / "plan.floorcue.json";
    dialog.set_output(out);
    dialog.accept();
    QCOMPARE(dialog.result(), static_cast<int>(QDialog::Accepted));
    QVERIFY(dialog.created_map() && *dialog.created_map() == out);
    const SemanticMap made = load_semantic_map(out);

    // What `floorcue new plan.svg -o OUT --units cm --resolution 0.1` does, through core.
    CadImportOptions o;
    o.units = CadUnits::kCentimetre;
    o.resolution_m_per_px = 0.1;
    o.map_path = out;
    o.image = default_floor_plan_image(out);
    const CadImportResult cli = new_map_from_cad(plan_svg(), o);
    const OccupancyGrid& got = made.levels.at(0).floor_plan.grid;
    const OccupancyGrid& want = cli.map.levels.at(0).floor_plan.grid;
    QCOMPARE(got.width_px(), want.width_px());
    QCOMPARE(got.height_px(), want.height_px());
    int differing = 0;
    for (int r = 0; r < got.height_px(); ++r) {
      for (int c = 0; c < got.width_px(); ++c) differing += got.state(c, r) != want.state(c, r) ? 1 : 0;
    }
    QCOMPARE(differing, 0);
    // The rooms themselves (id, name, category, region): the lab named from its label, the room
    // right of the opening unnamed (tests/data/cad/plan.svg); no objects (no door blocks).
    expect_same_rooms_and_objects(made.levels.at(0), cli.map.levels.at(0));
    if (QTest::currentTestFailed()) return;
    QCOMPARE(made.levels.at(0).rooms.size(), size_t{2});
    QCOMPARE(QString::fromStdString(made.levels.at(0).rooms[0].name), QString("Lab"));
    QCOMPARE(QString::fromStdString(made.levels.at(0).rooms[1].name), QString());
    QVERIFY(made.levels.at(0).objects.empty());
  }

  // A drawing with doors and named rooms ($INSUNITS 4, so "auto" works): the dialog's map has
  // the rooms and door objects of `floorcue new office_mm.dxf --resolution 0.1`, which are the
  // ones tests/data/cad/make_drawings.py draws.
  void aDxfWithDoorsMakesTheRoomsAndObjectsTheCliMakes() {
    const std::string& python = floorcue::test::python_with_module("ezdxf");
    if (python.empty()) QSKIP("no Python with ezdxf to write the test drawings");
    QTemporaryDir dir;
    const fs::path drawings = fs::path(dir.path().toStdString());
    const std::string cmd =
        floorcue::test::shell_quote(python) + " " +
        floorcue::test::shell_quote(fs::path(FLOORCUE_TEST_DATA_DIR) / "cad" / "make_drawings.py") + " " +
        floorcue::test::shell_quote(drawings) + " > /dev/null";
    QCOMPARE(std::system(cmd.c_str()), 0);
    const fs::path drawing = drawings / "office_mm.dxf";
    CadImportDialog dialog;
    dialog.set_drawing(drawing);
    dialog.findChild<QDoubleSpinBox*>("cadResolution")->setValue(0.1);
    QVERIFY(dialog.update_preview());
    const fs::path out = drawings / "office.floorcue.json";
    dialog.set_output(out);
    dialog.accept();
    QVERIFY(dialog.created_map() && *dialog.created_map() == out);
    const SemanticMap made = load_semantic_map(out);

    CadImportOptions o;
    o.resolution_m_per_px = 0.1;
    o.map_path = out;
    o.image = default_floor_plan_image(out);
    const CadImportResult cli = new_map_from_cad(drawing, o);
    expect_same_rooms_and_objects(made.levels.at(0), cli.map.levels.at(0));
    if (QTest::currentTestFailed()) return;
    const Level& level = made.levels.at(0);
    QCOMPARE(level.rooms.size(), size_t{3});
    QCOMPARE(QString::fromStdString(level.rooms[0].name), QString("Reception"));
    QCOMPARE(QString::fromStdString(level.rooms[1].name), QString("Office 1"));
    QCOMPARE(QString::fromStdString(level.rooms[2].name), QString("Kitchen"));
    // The three doors in their wall openings: the entrance x 1.0..1.9 in the 0.2 m outer wall,
    // door1 y 2.0..2.9 in the hairline wall x 4.05 (one 0.1 m cell), door2 x 6.0..6.9 in the
    // 0.2 m wall y 3.0; no fixtures (the dialog maps no blocks to classes).
    const std::vector<Rect> doors = {{1.0, -0.1, 1.9, 0.1}, {4.0, 2.0, 4.1, 2.9}, {6.0, 2.9, 6.9, 3.1}};
    QCOMPARE(level.objects.size(), doors.size());
    for (size_t i = 0; i < doors.size(); ++i) {
      const Object& got = level.objects[i];
      QCOMPARE(QString::fromStdString(got.class_name), QString("door"));
      QVERIFY2(std::abs(got.rect.x_min_m - doors[i].x_min_m) < 1e-6 &&
                   std::abs(got.rect.y_min_m - doors[i].y_min_m) < 1e-6 &&
                   std::abs(got.rect.x_max_m - doors[i].x_max_m) < 1e-6 &&
                   std::abs(got.rect.y_max_m - doors[i].y_max_m) < 1e-6,
               qPrintable(QString("door %1: [%2, %3, %4, %5]")
                              .arg(got.id)
                              .arg(got.rect.x_min_m)
                              .arg(got.rect.y_min_m)
                              .arg(got.rect.x_max_m)
                              .arg(got.rect.y_max_m)));
    }
  }

  void anExistingMapIsNotReplaced() {
    QTemporaryDir dir;
    const fs::path out = fs::path(dir.path().toStdString()) / "taken.floorcue.json";
    QFile f(QString::fromStdString(out.string()));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("mine");
    f.close();
    CadImportDialog dialog;
    dialog.set_drawing(plan_svg());
    dialog.findChild<QComboBox*>("cadUnits")->setCurrentText("cm");
    dialog.set_output(out);
    dialog.accept();
    QVERIFY(!dialog.created_map());
    QVERIFY(dialog.findChild<QLabel*>("cadMessage")->text().contains("already exists"));
    QCOMPARE(file_bytes(out), QByteArray("mine"));
  }
};

QTEST_MAIN(TestCadImport)
#include "test_cad_import.moc"
