#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/cad/cad_reader.hpp"
#include "core/formats/formats_plugin.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue::test {

// A Python 3 that can `import ezdxf` (FLOORCUE_PYTHON, python3 on PATH, /usr/bin/python3), or "".
[[nodiscard]] const std::string& python_with_ezdxf();

// The drawings of tests/data/cad/make_drawings.py, written once per test run into a temporary
// folder; empty when they cannot be made (no ezdxf, or the script failed: see stderr).
[[nodiscard]] const std::filesystem::path& cad_drawings_dir();

[[nodiscard]] std::filesystem::path cad_test_data(const std::string& name);  // tests/data/cad/<name>

// The state of the cell of `g` at map point (x, y); a point outside the grid fails the test.
[[nodiscard]] CellState state_at(const OccupancyGrid& g, double x_m, double y_m);

}  // namespace floorcue::test

// Skips when this build has no CAD support (no GDAL); fails when the formats plugin does not load
// (the test programs in build/tests/ find build/lib/floorcue/ as the installed programs do, and a
// plugin they cannot load must not pass as a skip).
#define FLOORCUE_REQUIRE_CAD()                                                               \
  do {                                                                                       \
    ASSERT_NE(::floorcue::formats_plugin(), nullptr) << ::floorcue::formats_plugin_status(); \
    if (!::floorcue::cad_support_available())                                                \
      GTEST_SKIP() << "this build has no CAD support (GDAL not found); skipping";            \
  } while (0)

// Skips when python3-ezdxf is missing or there is no CAD support; fails when ezdxf is there but
// the drawings cannot be made (a broken generator must not pass as a skip).
#define FLOORCUE_REQUIRE_EZDXF_DRAWINGS()                                                  \
  do {                                                                                     \
    FLOORCUE_REQUIRE_CAD();                                                                \
    if (::floorcue::test::python_with_ezdxf().empty())                                     \
      GTEST_SKIP() << "python3 with ezdxf (Debian python3-ezdxf) not available; skipping"; \
    if (::floorcue::test::cad_drawings_dir().empty())                                      \
      FAIL() << "ezdxf is there but make_drawings.py failed (its error is above)";         \
  } while (0)
