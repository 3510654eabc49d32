#pragma once

#include <QStringList>

namespace floorcue::editor {

// The most recently opened or saved maps, newest first, kept in QSettings.
class RecentFiles {
 public:
  static constexpr int kMaxEntries = 10;

  [[nodiscard]] static QStringList list();
  static void add(const QString& path);
  static void remove(const QString& path);
  static void clear();
};

}  // namespace floorcue::editor
