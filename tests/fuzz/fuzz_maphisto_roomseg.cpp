// Fuzz target: the MAPhisto importer's roomseg image (room labels by pixel colour), in a
// folder with a valid floor.config (maphisto_fixture.hpp).
//
// Random bytes are almost never a PNG, so the input mostly describes an image that is then
// encoded as one: byte 0 picks the pixel layout (grey 8-bit, BGR, BGRA, grey 16-bit; from 4 on,
// the rest of the input is written as the file unchanged), bytes 1 and 2 are signed changes of
// the floor plan's width and height (a roomseg of the wrong size must be refused clearly), and
// the rest is the pixel data, repeated to fill the image.
#include <cstdint>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_write.hpp"
#include "core/map/maphisto.hpp"
#include "tests/fuzz/maphisto_fixture.hpp"
#include "tests/fuzz/support.hpp"

namespace {

constexpr int kWidth = 120;  // the fixture's floor plan
constexpr int kHeight = 80;

std::string encode(const uint8_t* data, size_t size) {
  const int kind = data[0] % 4;
  const int width = std::max(1, kWidth + static_cast<int8_t>(data[1]) / 16);
  const int height = std::max(1, kHeight + static_cast<int8_t>(data[2]) / 16);
  const int types[] = {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1};
  cv::Mat image(height, width, types[kind]);
  const uint8_t* pixels = data + 3;
  const size_t n = size - 3;
  const size_t total = image.total() * image.elemSize();
  for (size_t i = 0; i < total; ++i) image.data[i] = n == 0 ? 0 : pixels[i % n];
  std::vector<uchar> png;
  cv::imencode(".png", image, png);
  return {png.begin(), png.end()};
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace floorcue;
  // The fixture's own roomseg as a described image: grey labels, same size, one row of pixels.
  std::string seed("\0\0\0", 3);
  const cv::Mat labels =
      cv::imread((fuzz::maphisto_folder() / kMaphistoRoomSegName).string(), cv::IMREAD_UNCHANGED);
  if (!labels.empty() && labels.type() == CV_8UC1)
    seed.append(reinterpret_cast<const char*>(labels.data), labels.total());
  fuzz::write_seeds_if_asked({seed, "\4" + read_file(fuzz::maphisto_folder() / kMaphistoRoomSegName)});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  if (size < 3) return 0;
  const std::string file =
      data[0] >= 4 ? std::string(reinterpret_cast<const char*>(data + 1), size - 1) : encode(data, size);
  const std::filesystem::path& folder = fuzz::maphisto_folder();
  {
    std::ofstream out(folder / kMaphistoRoomSegName, std::ios::binary | std::ios::trunc);
    out.write(file.data(), static_cast<std::streamsize>(file.size()));
  }
  fuzz::expect_clean([&] { (void)import_maphisto(folder); });
  return 0;
}
