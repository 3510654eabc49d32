#include "editor/widgets/categories_dialog.hpp"

#include <set>

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace floorcue::editor {

namespace {

QListWidgetItem* make_item(const QString& text, const QString& original) {
  auto* item = new QListWidgetItem(text);
  item->setFlags(item->flags() | Qt::ItemIsEditable);
  item->setData(Qt::UserRole, original);  // "" = added in this dialog
  return item;
}

}  // namespace

CategoriesDialog::CategoriesDialog(const std::vector<std::string>& categories, QWidget* parent)
    : QDialog(parent), list_(new QListWidget(this)) {
  setWindowTitle(tr("Room categories"));
  list_->setObjectName("categoryList");
  for (const std::string& c : categories) {
    const QString name = QString::fromStdString(c);
    list_->addItem(make_item(name, name));
  }
  auto* add_button = new QPushButton(tr("Add"), this);
  auto* remove_button = new QPushButton(tr("Remove"), this);
  auto* up_button = new QPushButton(tr("Up"), this);
  auto* down_button = new QPushButton(tr("Down"), this);
  auto* side = new QVBoxLayout;
  for (QPushButton* b : {add_button, remove_button, up_button, down_button}) side->addWidget(b);
  side->addStretch();
  auto* row = new QHBoxLayout;
  row->addWidget(list_);
  row->addLayout(side);
  auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Double-click a category to rename it. Rooms follow a renamed category;\n"
                                  "rooms of a removed category get none."),
                               this));
  layout->addLayout(row);
  layout->addWidget(box);
  connect(add_button, &QPushButton::clicked, this, &CategoriesDialog::add);
  connect(remove_button, &QPushButton::clicked, this, &CategoriesDialog::remove_current);
  connect(up_button, &QPushButton::clicked, this, [this] { move_current(-1); });
  connect(down_button, &QPushButton::clicked, this, [this] { move_current(1); });
  connect(box, &QDialogButtonBox::accepted, this, &CategoriesDialog::accept);
  connect(box, &QDialogButtonBox::rejected, this, &CategoriesDialog::reject);
}

std::vector<std::string> CategoriesDialog::categories() const {
  std::vector<std::string> out;
  for (int i = 0; i < list_->count(); ++i) out.push_back(list_->item(i)->text().trimmed().toStdString());
  return out;
}

std::map<std::string, std::string> CategoriesDialog::renamed() const {
  std::map<std::string, std::string> out;
  for (int i = 0; i < list_->count(); ++i) {
    const QString original = list_->item(i)->data(Qt::UserRole).toString();
    const QString now = list_->item(i)->text().trimmed();
    if (!original.isEmpty() && original != now) out[original.toStdString()] = now.toStdString();
  }
  return out;
}

QString CategoriesDialog::problem() const {
  std::set<std::string> seen;
  for (const std::string& c : categories()) {
    if (c.empty()) return tr("A category has no name.");
    if (!seen.insert(c).second)
      return tr("The category \u201c%1\u201d is listed twice.").arg(QString::fromStdString(c));
  }
  return {};
}

void CategoriesDialog::accept() {
  if (const QString why = problem(); !why.isEmpty()) {
    QMessageBox::warning(this, windowTitle(), why);
    return;
  }
  QDialog::accept();
}

void CategoriesDialog::add() {
  QListWidgetItem* item = make_item(tr("new category"), {});
  list_->addItem(item);
  list_->setCurrentItem(item);
  list_->editItem(item);
}

void CategoriesDialog::remove_current() { delete list_->currentItem(); }

void CategoriesDialog::move_current(int by) {
  const int row = list_->currentRow();
  const int to = row + by;
  if (row < 0 || to < 0 || to >= list_->count()) return;
  QListWidgetItem* item = list_->takeItem(row);
  list_->insertItem(to, item);
  list_->setCurrentRow(to);
}

}  // namespace floorcue::editor
