#pragma once

#include <QWidget>

#include "core/lint/lint.hpp"

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace floorcue::editor {

class LintRunner;
class MapDocument;

// The lint findings of the map as it is now (updated after every edit by LintRunner).
// Clicking a finding selects the room or object it is about and frames it in the view.
class LintPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit LintPanel(LintRunner* runner, QWidget* parent = nullptr);

  void set_document(MapDocument* document);
  [[nodiscard]] int finding_count() const;
  // Selects and frames what finding `row` is about (what a click does).
  void activate(int row);

 Q_SIGNALS:
  void frameRequested(const floorcue::Rect& world);

 private:
  void show_report(const LintReport& report);

  LintRunner* runner_;
  MapDocument* document_ = nullptr;
  QLabel* summary_;
  QTreeWidget* list_;
  LintReport report_;
};

}  // namespace floorcue::editor
