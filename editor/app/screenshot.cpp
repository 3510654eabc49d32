#include "editor/app/screenshot.hpp"

#include <QApplication>
#include <QBuffer>
#include <QPixmap>
#include <QWidget>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"

namespace floorcue::editor {

void save_screenshot(QWidget& window, const std::filesystem::path& png_path) {
  QApplication::processEvents();
  const QPixmap pixmap = window.grab();
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (pixmap.isNull() || !pixmap.save(&buffer, "PNG"))
    throw Error("cannot render the window", {png_path.string()});
  write_file_atomic(png_path, std::string_view(png.constData(), static_cast<size_t>(png.size())));
}

}  // namespace floorcue::editor
