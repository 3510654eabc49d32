#include "core/cad/cad_floor.hpp"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace floorcue {

cv::Mat outside_cells(const cv::Mat& walls, const cv::Mat& barriers) {
  cv::Mat open = (walls == 0);
  if (!barriers.empty()) open &= (barriers == 0);
  cv::Mat labels;
  const int n = cv::connectedComponents(open, labels, 4, CV_32S);
  std::vector<bool> touches_border(static_cast<size_t>(n), false);
  const auto note = [&](int row, int col) {
    const int l = labels.at<int>(row, col);
    if (l > 0) touches_border[static_cast<size_t>(l)] = true;
  };
  for (int c = 0; c < labels.cols; ++c) {
    note(0, c);
    note(labels.rows - 1, c);
  }
  for (int r = 0; r < labels.rows; ++r) {
    note(r, 0);
    note(r, labels.cols - 1);
  }
  cv::Mat outside = cv::Mat::zeros(walls.size(), CV_8U);
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int l = labels.at<int>(r, c);
      if (l > 0 && touches_border[static_cast<size_t>(l)]) outside.at<uint8_t>(r, c) = 255;
    }
  }
  return outside;
}

int fill_cavities(cv::Mat& walls, const cv::Mat& outside, double max_width_m, double resolution_m_per_px) {
  if (!(max_width_m > 0.0)) return 0;
  const cv::Mat free_inside = (walls == 0) & (outside == 0);
  cv::Mat labels;
  const int n = cv::connectedComponents(free_inside, labels, 4, CV_32S);
  cv::Mat distance;  // cells from a free cell to the nearest other cell, centre to centre
  cv::distanceTransform(free_inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::vector<float> widest(static_cast<size_t>(n), 0.0F);
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int l = labels.at<int>(r, c);
      if (l > 0) widest[static_cast<size_t>(l)] = std::max(widest[static_cast<size_t>(l)], distance.at<float>(r, c));
    }
  }
  // A pocket k cells wide has cells at distance about (k + 1) / 2 from its sides.
  std::vector<bool> cavity(static_cast<size_t>(n), false);
  for (int l = 1; l < n; ++l) {
    const double width_m = (2.0 * static_cast<double>(widest[static_cast<size_t>(l)]) - 1.0) * resolution_m_per_px;
    cavity[static_cast<size_t>(l)] = width_m < max_width_m;
  }
  int filled = 0;
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int l = labels.at<int>(r, c);
      if (l > 0 && cavity[static_cast<size_t>(l)]) {
        walls.at<uint8_t>(r, c) = 255;
        ++filled;
      }
    }
  }
  return filled;
}

OccupancyGrid floor_plan_grid(const OccupancyGrid& frame, const cv::Mat& walls, const cv::Mat& outside) {
  OccupancyGrid grid(frame.width_px(), frame.height_px(), frame.resolution_m_per_px(), frame.origin_m(), 0);
  for (int r = 0; r < grid.height_px(); ++r) {
    for (int c = 0; c < grid.width_px(); ++c) {
      if (walls.at<uint8_t>(r, c) != 0) {
        grid.set_value(c, r, 100);
      } else if (outside.at<uint8_t>(r, c) != 0) {
        grid.set_value(c, r, -1);
      }
    }
  }
  return grid;
}

}  // namespace floorcue
