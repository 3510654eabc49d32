// Fuzz target: the small JSON configuration readers, chosen by the first byte:
// 0 localizer config, 1 lint config, 2 room classifier, 3 sensor rig. Each must answer any
// text with a value or a floorcue::Error.
#include <cstdint>

#include "core/lint/lint_config.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/localization/room_classifier.hpp"
#include "core/sim/sensor_rig.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  if (size == 0) return 0;
  const std::string_view text = fuzz::as_text(data + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      fuzz::expect_clean([&] { (void)parse_localizer_config(text, "fuzz.localizer.json"); });
      break;
    case 1:
      fuzz::expect_clean([&] { (void)parse_lint_config(text, "fuzz.lint.json"); });
      break;
    case 2:
      fuzz::expect_clean([&] { (void)parse_room_classifier(text, "fuzz.rooms.json"); });
      break;
    default:
      fuzz::expect_clean([&] { (void)sim::parse_sensor_rig(text, "fuzz.rig.json"); });
      break;
  }
  return 0;
}
