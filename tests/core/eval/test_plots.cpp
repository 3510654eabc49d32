#include "core/eval/plots.hpp"

#include <gtest/gtest.h>

#include "core/eval/runner.hpp"

namespace floorcue {
namespace {

// The success chart's title runs 8 px from the left edge; with few methods the chart was
// narrower than it and cut it off ("Success rate per method (all lo", issue 28). Whatever the
// number of methods, the image's last columns in the title's band stay background.
TEST(SuccessPlot, ShowsItsWholeTitleForAnyNumberOfMethods) {
  const std::vector<Method> all = {Method::kMcl, Method::kHmcl, Method::kSmcl,
                                   Method::kHsmcl, Method::kTmcl, Method::kAmcl};
  for (size_t n = 1; n <= all.size(); ++n) {
    EvaluationResult result;
    result.methods.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    const cv::Mat image = plot_success(result);
    ASSERT_FALSE(image.empty());
    int inked = 0;
    for (int row = 4; row < 30; ++row) {
      for (int col = image.cols - 6; col < image.cols; ++col) {
        const cv::Vec3b v = image.at<cv::Vec3b>(row, col);
        inked += (v[0] < 200 || v[1] < 200 || v[2] < 200) ? 1 : 0;
      }
    }
    EXPECT_EQ(inked, 0) << n << " methods: the title reaches the image's right edge";
    // And the title is there: dark pixels in its band.
    int title = 0;
    for (int row = 4; row < 30; ++row)
      for (int col = 8; col < 60; ++col) title += image.at<cv::Vec3b>(row, col)[0] < 128 ? 1 : 0;
    EXPECT_GT(title, 20) << n;
  }
}

}  // namespace
}  // namespace floorcue
