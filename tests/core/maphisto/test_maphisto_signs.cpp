// Signs through MAPhisto / hsmcl folders: export writes TextMaps/<room>.png as the paper's code
// reads them (PlaceRecognition.cpp), import reads them back as signs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/common/pose2.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::TempDir;

SemanticMap demo() { return load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json"); }

TEST(MaphistoSigns, DoorSignsSurviveExportAndImportAsTextMaps) {
  const SemanticMap map = demo();
  TempDir out;
  (void)export_maphisto(map, 0, out.path());
  // hsmcl's channels: the heading a reader faces (green) at the first readable (blue) pixel.
  const cv::Mat office = cv::imread((out.path() / "TextMaps" / "Office 101.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(office.empty());
  const MaphistoImport back = import_maphisto(out.path());
  const Level& before = map.levels[0];
  const Level& after = back.map.levels[0];
  ASSERT_EQ(after.signs.size(), before.signs.size());
  for (const Sign& s : before.signs) {
    const auto it = std::find_if(after.signs.begin(), after.signs.end(), [&](const Sign& t) { return t.room_id == s.room_id; });
    ASSERT_NE(it, after.signs.end()) << "room " << s.room_id;
    EXPECT_EQ(after.sign_text(*it), before.sign_text(s));
    // The footprint is one cell (0.05 m): its centre is within half a cell's diagonal.
    EXPECT_LE((it->position - s.position).norm(), 0.036) << before.sign_text(s);
    // Headings are 256 steps of 2 pi.
    EXPECT_LE(std::abs(wrap_angle(it->facing_rad - s.facing_rad)), 3.1416 / 255 + 1e-9) << before.sign_text(s);
  }
}

TEST(MaphistoSigns, SignsMaphistoCannotHoldAreNamedNotWritten) {
  SemanticMap map = demo();
  map.levels[0].signs[0].text = "Reception";  // its own text: TextMaps show room names only
  TempDir out;
  const Diagnostics notes = export_maphisto(map, 0, out.path());
  const auto it = std::find_if(notes.begin(), notes.end(), [](const Diagnostic& d) {
    return d.message.find("(\"Reception\") is not exported") != std::string::npos;
  });
  EXPECT_NE(it, notes.end());
  EXPECT_EQ(import_maphisto(out.path()).map.levels[0].signs.size(), 7U);
}

TEST(MaphistoSigns, AMisshapenTextMapIsAWarningNotAnError) {
  const SemanticMap map = demo();
  TempDir out;
  (void)export_maphisto(map, 0, out.path());
  ASSERT_TRUE(cv::imwrite((out.path() / "TextMaps" / "Kitchen.png").string(), cv::Mat::zeros(10, 10, CV_8UC3)));
  const MaphistoImport back = import_maphisto(out.path());
  EXPECT_EQ(back.map.levels[0].signs.size(), 7U);
  const auto it = std::find_if(back.warnings.begin(), back.warnings.end(), [](const Diagnostic& d) {
    return d.message.find("is 10 x 10 px") != std::string::npos && d.where.file.find("Kitchen.png") != std::string::npos;
  });
  EXPECT_NE(it, back.warnings.end());
}

}  // namespace
}  // namespace floorcue
