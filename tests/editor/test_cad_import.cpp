// File > New from CAD drawing (issue 11): layers listed with the CLI's default roles, units and
// resolution, a preview, and OK making the map `floorcue new PLAN.svg` makes.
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

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

namespace {
fs::path plan_svg() { return fs::path(FLOORCUE_TEST_DATA_DIR) / "cad" / "plan.svg"; }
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
    // SVG has no unit: with "auto" the import says so, plainly.
    auto* message = dialog.findChild<QLabel*>("cadMessage");
    QVERIFY(!message->text().isEmpty());
    QVERIFY(dialog.findChild<QLabel*>("cadPreview")->pixmap().isNull());

    dialog.findChild<QComboBox*>("cadUnits")->setCurrentText("cm");
    dialog.findChild<QDoubleSpinBox*>("cadResolution")->setValue(0.1);
    QVERIFY(dialog.update_preview());
    QVERIFY(!dialog.findChild<QLabel*>("cadPreview")->pixmap().isNull());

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
    QCOMPARE(made.levels.at(0).rooms.size(), cli.map.levels.at(0).rooms.size());
    QCOMPARE(made.levels.at(0).objects.size(), cli.map.levels.at(0).objects.size());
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
