#include "StudyBrowserDialog.h"

#include "Core/Error.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>
#include <set>

namespace tv {

namespace {

enum Column { ColumnName, ColumnRole, ColumnModality, ColumnSize, ColumnReason, ColumnUid };
constexpr int kUidRole = Qt::UserRole;

QString patientKey(const DicomSeries& s) { return QString::fromStdString(s.patientId.empty() ? s.patientName : s.patientId); }
QString dateOf(const DicomSeries& s) { return QString::fromStdString(!s.studyDate.empty() ? s.studyDate : s.seriesDate); }

} // namespace

StudyBrowserDialog::StudyBrowserDialog(ImportCandidates candidates, QWidget* parent)
    : QDialog(parent), candidates_(std::move(candidates)) {
  setWindowTitle("Import DICOM folder");
  resize(980, 520);
  auto* layout = new QVBoxLayout(this);
  auto* source = new QLabel(QString("<b>%1</b> — %2 image series, %3 other files skipped")
                                .arg(QString::fromStdString(candidates_.sourceFolder).toHtmlEscaped())
                                .arg(candidates_.series.size())
                                .arg(candidates_.skipped.size()));
  source->setObjectName("source");
  layout->addWidget(source);
  patient_ = new QComboBox;
  patient_->setObjectName("patient");
  std::set<QString> seen;
  for (const ImportSeries& s : candidates_.series) {
    const QString key = patientKey(s.series);
    if (seen.insert(key).second)
      patient_->addItem(key + "  " + QString::fromStdString(s.series.patientName), key);
  }
  auto* patientRow = new QHBoxLayout;
  patientRow->addWidget(new QLabel("Patient:"));
  patientRow->addWidget(patient_, 1);
  layout->addLayout(patientRow);
  tree_ = new QTreeWidget;
  tree_->setObjectName("series");
  tree_->setHeaderLabels({"Date / series", "Role", "Modality", "Size", "Why this role", "Series UID"});
  tree_->setRootIsDecorated(true);
  layout->addWidget(tree_, 1);
  problem_ = new QLabel;
  problem_->setObjectName("problem");
  problem_->setWordWrap(true);
  problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problem_->setStyleSheet("color: #b00020");
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
  buttons->addButton("Import", QDialogButtonBox::AcceptRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &StudyBrowserDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  connect(patient_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) { showPatient(i); });
  showPatient(0);
}

void StudyBrowserDialog::showPatient(int index) {
  tree_->clear();
  const QString key = patient_->itemData(index).toString();
  std::map<QString, QTreeWidgetItem*> dates;
  for (const ImportSeries& s : candidates_.series) {
    if (patientKey(s.series) != key) continue;
    const QString date = dateOf(s.series);
    if (!dates.count(date)) {
      auto* item = new QTreeWidgetItem({date.isEmpty() ? "(no date)" : date});
      item->setData(ColumnName, kUidRole, date);
      dates[date] = item;
    }
    const Geometry& g = s.series.geometry;
    auto* item = new QTreeWidgetItem(dates[date], {QString::fromStdString(s.series.description), QString(),
                                                   QString::fromStdString(s.series.modality),
                                                   QString("%1×%2×%3").arg(g.size[0]).arg(g.size[1]).arg(g.size[2]),
                                                   QString::fromStdString(s.roleReason), QString::fromStdString(s.series.uid)});
    item->setData(ColumnName, kUidRole, QString::fromStdString(s.series.uid));
  }
  // Dates in order, the first two checked: the default time points, as the CLI takes them.
  int n = 0;
  for (auto& [date, item] : dates) {
    tree_->addTopLevelItem(item);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(ColumnName, n++ < 2 ? Qt::Checked : Qt::Unchecked);
    item->setExpanded(true);
    for (int c = 0; c < item->childCount(); ++c) {
      QTreeWidgetItem* child = item->child(c);
      auto* box = new QComboBox;
      box->addItems({"T1", "T2", "PET", "none"});
      for (const ImportSeries& s : candidates_.series)
        if (QString::fromStdString(s.series.uid) == child->data(ColumnName, kUidRole).toString())
          box->setCurrentText(s.role.empty() ? "none" : QString::fromStdString(s.role));
      tree_->setItemWidget(child, ColumnRole, box);
    }
  }
  for (int c = 0; c < ColumnUid; ++c) tree_->resizeColumnToContents(c);
  problem_->clear();
}

QComboBox* StudyBrowserDialog::roleBox(QTreeWidgetItem* item) const {
  return qobject_cast<QComboBox*>(tree_->itemWidget(item, ColumnRole));
}

StudyImportOptions StudyBrowserDialog::options() const {
  StudyImportOptions o;
  o.patientId = patient_->currentData().toString().toStdString();
  std::vector<std::string> checked;
  for (int d = 0; d < tree_->topLevelItemCount(); ++d) {
    QTreeWidgetItem* date = tree_->topLevelItem(d);
    if (date->checkState(ColumnName) == Qt::Checked) checked.push_back(date->data(ColumnName, kUidRole).toString().toStdString());
    for (int c = 0; c < date->childCount(); ++c)
      if (QComboBox* box = roleBox(date->child(c)))
        o.roles[date->child(c)->data(ColumnName, kUidRole).toString().toStdString()] = box->currentText().toStdString();
  }
  if (checked.size() == 2) {
    o.referenceDate = checked[0];
    o.followUpDate = checked[1];
  } else if (!checked.empty()) {
    o.referenceDate = checked[0]; // planStudyImport names what is missing
  }
  return o;
}

bool StudyBrowserDialog::setRole(const QString& seriesUid, const QString& role) {
  for (int d = 0; d < tree_->topLevelItemCount(); ++d)
    for (int c = 0; c < tree_->topLevelItem(d)->childCount(); ++c) {
      QTreeWidgetItem* item = tree_->topLevelItem(d)->child(c);
      if (item->data(ColumnName, kUidRole).toString() != seriesUid) continue;
      QComboBox* box = roleBox(item);
      const int i = box ? box->findText(role) : -1;
      if (i < 0) return false;
      box->setCurrentIndex(i);
      return true;
    }
  return false;
}

bool StudyBrowserDialog::setDateChecked(const QString& date, bool checked) {
  for (int d = 0; d < tree_->topLevelItemCount(); ++d)
    if (tree_->topLevelItem(d)->data(ColumnName, kUidRole).toString() == date) {
      tree_->topLevelItem(d)->setCheckState(ColumnName, checked ? Qt::Checked : Qt::Unchecked);
      return true;
    }
  return false;
}

QString StudyBrowserDialog::problem() const { return problem_->text(); }

void StudyBrowserDialog::accept() {
  const StudyImportOptions o = options();
  const int checked = o.followUpDate.empty() ? (o.referenceDate.empty() ? 0 : 1) : 2;
  if (checked != 2) {
    problem_->setText(QString("Check two dates as the time points (%1 checked).").arg(checked));
    return;
  }
  try {
    plan_ = planStudyImport(candidates_, o);
  } catch (const InputError& e) {
    // The planner's message names the folder first; the dialog already shows it.
    problem_->setText(QString::fromStdString(e.problem()));
    return;
  }
  QDialog::accept();
}

} // namespace tv
