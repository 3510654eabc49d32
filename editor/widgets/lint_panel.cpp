#include "editor/widgets/lint_panel.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cctype>
#include <optional>
#include <string>

#include "editor/document/lint_runner.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {

QColor severity_color(Severity s) {
  switch (s) {
    case Severity::kError:
      return {200, 30, 30};
    case Severity::kWarning:
      return {190, 120, 0};
    case Severity::kInfo:
      break;
  }
  return {60, 60, 60};
}

// A square around a point, for findings that only have a position.
Rect around(double x_m, double y_m) { return {x_m - 1, y_m - 1, x_m + 1, y_m + 1}; }

// The sign a finding's JSON pointer is about ("/levels/L/signs/S...": lint FC701-FC705), as its
// index on level L.
std::optional<size_t> sign_index(const std::string& pointer, int level) {
  const std::string prefix = "/levels/" + std::to_string(level) + "/signs/";
  if (!pointer.starts_with(prefix)) return std::nullopt;
  size_t end = prefix.size();
  while (end < pointer.size() && std::isdigit(static_cast<unsigned char>(pointer[end])) != 0) ++end;
  if (end == prefix.size() || (end < pointer.size() && pointer[end] != '/')) return std::nullopt;
  return std::stoul(pointer.substr(prefix.size(), end - prefix.size()));
}

}  // namespace

LintPanel::LintPanel(LintRunner* runner, QWidget* parent)
    : QWidget(parent), runner_(runner), summary_(new QLabel(this)), list_(new QTreeWidget(this)) {
  list_->setObjectName("lintList");
  list_->setColumnCount(3);
  list_->setHeaderLabels({tr("Severity"), tr("Rule"), tr("Finding")});
  list_->setRootIsDecorated(false);
  list_->setWordWrap(true);
  list_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  list_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  list_->setToolTip(tr("Click a finding to select and frame what it is about"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(summary_);
  layout->addWidget(list_, 1);
  connect(list_, &QTreeWidget::itemClicked, this,
          [this](QTreeWidgetItem* item) { activate(list_->indexOfTopLevelItem(item)); });
  connect(runner_, &LintRunner::started, this, [this] {
    if (report_.findings.empty()) summary_->setText(tr("Linting\u2026"));
  });
  connect(runner_, &LintRunner::reportReady, this, &LintPanel::show_report);
  connect(runner_, &LintRunner::configProblem, this,
          [this](const QString& why) { summary_->setText(tr("lint.json ignored: %1").arg(why)); });
}

void LintPanel::set_document(MapDocument* document) { document_ = document; }

int LintPanel::finding_count() const { return list_->topLevelItemCount(); }

void LintPanel::show_report(const LintReport& report) {
  report_ = report;
  list_->clear();
  for (const Diagnostic& d : report_.findings) {
    auto* item = new QTreeWidgetItem(list_);
    item->setText(0, QString::fromLatin1(to_string(d.severity)));
    item->setForeground(0, severity_color(d.severity));
    item->setText(1, QString::fromStdString(d.rule));
    item->setText(2, QString::fromStdString(d.message));
    item->setToolTip(2, QString::fromStdString(d.message));
  }
  const int errors = report_.count(Severity::kError);
  const int warnings = report_.count(Severity::kWarning);
  summary_->setText(document_ == nullptr ? QString()
                    : report_.findings.empty()
                        ? tr("No findings")
                        : tr("%1 errors, %2 warnings, %3 notes")
                              .arg(errors)
                              .arg(warnings)
                              .arg(static_cast<int>(report_.findings.size()) - errors - warnings));
}

void LintPanel::activate(int row) {
  if (document_ == nullptr || row < 0 || row >= static_cast<int>(report_.findings.size())) return;
  const Diagnostic& d = report_.findings[static_cast<size_t>(row)];
  if (d.level && *d.level != document_->level_index()) document_->set_level_index(*d.level);
  const Level& level = document_->level();
  if (const std::optional<size_t> s = sign_index(d.where.pointer, document_->level_index());
      s && *s < level.signs.size()) {
    const Sign& sign = level.signs[*s];
    document_->set_selected_room(-1);
    document_->set_selected_sign(sign.id);
    emit frameRequested(around(sign.position.x(), sign.position.y()));
    return;
  }
  if (d.object_id) {
    if (const Object* o = level.find_object(*d.object_id)) {
      document_->set_selected_room(-1);
      document_->set_selected_objects({o->id});
      emit frameRequested(o->rect.normalized());
      return;
    }
  }
  if (d.room_id) {
    if (const Room* r = level.find_room(*d.room_id)) {
      document_->set_selected_objects({});
      document_->set_selected_room(r->id);
      if (r->region.size() >= 3) emit frameRequested(bounding_box(r->region));
      return;
    }
  }
  if (d.x_m && d.y_m) emit frameRequested(around(*d.x_m, *d.y_m));
}

}  // namespace floorcue::editor
