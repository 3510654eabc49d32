#include "tests/core/cad/cad_test_support.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>

#include "tests/support/test_support.hpp"

namespace floorcue::test {

const std::string& python_with_ezdxf() { return python_with_module("ezdxf"); }

const std::filesystem::path& cad_drawings_dir() {
  static std::unique_ptr<TempDir> dir;  // lives until the test binary exits
  static const std::filesystem::path made = []() -> std::filesystem::path {
    if (python_with_ezdxf().empty()) return {};
    dir = std::make_unique<TempDir>();
    const std::string cmd = "\"" + python_with_ezdxf() + "\" \"" +
                            cad_test_data("make_drawings.py").string() + "\" \"" + dir->path().string() +
                            "\"";
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "make_drawings.py failed: " << cmd << "\n";
      return {};
    }
    return dir->path();
  }();
  return made;
}

std::filesystem::path cad_test_data(const std::string& name) { return test_data_dir() / "cad" / name; }

CellState state_at(const OccupancyGrid& g, double x_m, double y_m) {
  const Eigen::Vector2i c = g.world_to_cell({x_m, y_m});
  EXPECT_TRUE(g.contains(c.x(), c.y())) << x_m << ", " << y_m;
  return g.state(c.x(), c.y());
}

}  // namespace floorcue::test
