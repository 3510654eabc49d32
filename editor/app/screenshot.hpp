#pragma once

#include <filesystem>

class QWidget;

namespace floorcue::editor {

// Renders the window as it would appear on screen (after letting pending layout and paint
// events run) and writes it as a PNG. Throws floorcue::Error when the file cannot be written.
void save_screenshot(QWidget& window, const std::filesystem::path& png_path);

}  // namespace floorcue::editor
