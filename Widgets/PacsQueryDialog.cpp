#include "PacsQueryDialog.h"

#include "Core/Error.h"
#include "Pacs/PacsRetrieve.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <set>

namespace tv {

namespace {

/// Progress of work on a pool thread, shown by the dialog on the UI thread.
class DialogProgress final : public ProgressReporter {
public:
  explicit DialogProgress(QPointer<PacsQueryDialog> dialog, QProgressBar* bar, QLabel* label)
      : dialog_(dialog), bar_(bar), label_(label) {}
  void report(double fraction, const std::string& stage) override {
    const QPointer<PacsQueryDialog> dialog = dialog_;
    QProgressBar* bar = bar_;
    QLabel* label = label_;
    const QString text = QString::fromStdString(stage);
    QMetaObject::invokeMethod(
        dialog_.data(),
        [dialog, bar, label, fraction, text] {
          if (!dialog) return;
          bar->setValue(int(fraction * 100 + 0.5));
          label->setText(text);
        },
        Qt::QueuedConnection);
  }

private:
  QPointer<PacsQueryDialog> dialog_;
  QProgressBar* bar_;
  QLabel* label_;
};

struct Outcome {
  std::vector<PacsStudy> studies;
  QString folder, error;
  bool cancelled = false;
};

} // namespace

PacsQueryDialog::PacsQueryDialog(const QString& cacheFolder, QWidget* parent)
    : QDialog(parent), cacheFolder_(cacheFolder) {
  setWindowTitle("Query PACS");
  resize(900, 520);
  host_ = new QLineEdit;
  port_ = new QSpinBox;
  port_->setRange(1, 65535);
  calledAet_ = new QLineEdit;
  callingAet_ = new QLineEdit;
  for (QLineEdit* aet : {calledAet_, callingAet_}) aet->setMaxLength(16);
  timeout_ = new QSpinBox;
  timeout_->setRange(1, 3600);
  timeout_->setSuffix(" s");
  patientId_ = new QLineEdit;
  name_ = new QLineEdit;
  name_->setPlaceholderText("DOE^J*");
  dateFrom_ = new QLineEdit;
  dateTo_ = new QLineEdit;
  for (QLineEdit* date : {dateFrom_, dateTo_}) {
    date->setPlaceholderText("YYYYMMDD");
    date->setInputMask("99999999;_");
    date->clear();
  }

  auto* connectionForm = new QFormLayout;
  connectionForm->addRow("Host", host_);
  connectionForm->addRow("Port", port_);
  connectionForm->addRow("Called AE title (PACS)", calledAet_);
  connectionForm->addRow("Calling AE title (ours)", callingAet_);
  connectionForm->addRow("Timeout", timeout_);
  auto* searchForm = new QFormLayout;
  searchForm->addRow("Patient ID", patientId_);
  searchForm->addRow("Patient name", name_);
  auto* dates = new QHBoxLayout;
  dates->addWidget(dateFrom_);
  dates->addWidget(new QLabel("to"));
  dates->addWidget(dateTo_);
  searchForm->addRow("Study date", dates);
  auto* forms = new QHBoxLayout;
  forms->addLayout(connectionForm);
  forms->addLayout(searchForm);

  table_ = new QTableWidget(0, 7);
  table_->setHorizontalHeaderLabels({"Patient ID", "Name", "Date", "Modalities", "Series", "Description", "Study UID"});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);

  search_ = new QPushButton("&Search");
  retrieve_ = new QPushButton("&Retrieve");
  retrieve_->setEnabled(false);
  cancel_ = new QPushButton("Cancel retrieve");
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  status_ = new QLabel("ready");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(search_);
  buttons->addWidget(retrieve_);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(cancel_);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(forms);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(close);

  connect(search_, &QPushButton::clicked, this, &PacsQueryDialog::search);
  connect(retrieve_, &QPushButton::clicked, this, &PacsQueryDialog::retrieve);
  connect(cancel_, &QPushButton::clicked, this, &PacsQueryDialog::cancelWork);
  connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
  setConnection(savedConnection());
}

PacsQueryDialog::~PacsQueryDialog() {
  if (work_) work_->requestCancel(); // the pool thread stops at its next instance
}

PacsConnection PacsQueryDialog::savedConnection() {
  QSettings settings;
  PacsConnection c;
  c.host = settings.value("pacs/host", "127.0.0.1").toString().toStdString();
  c.port = settings.value("pacs/port", 4242).toInt();
  c.calledAet = settings.value("pacs/calledAet", "ORTHANC").toString().toStdString();
  c.callingAet = settings.value("pacs/callingAet", "TUMORVIS").toString().toStdString();
  c.timeoutSeconds = settings.value("pacs/timeout", 30).toInt();
  return c;
}

void PacsQueryDialog::saveConnection() const {
  const PacsConnection c = connection();
  QSettings settings;
  settings.setValue("pacs/host", QString::fromStdString(c.host));
  settings.setValue("pacs/port", c.port);
  settings.setValue("pacs/calledAet", QString::fromStdString(c.calledAet));
  settings.setValue("pacs/callingAet", QString::fromStdString(c.callingAet));
  settings.setValue("pacs/timeout", c.timeoutSeconds);
}

PacsConnection PacsQueryDialog::connection() const {
  PacsConnection c;
  c.host = host_->text().trimmed().toStdString();
  c.port = port_->value();
  c.calledAet = calledAet_->text().trimmed().toStdString();
  c.callingAet = callingAet_->text().trimmed().toStdString();
  c.timeoutSeconds = timeout_->value();
  return c;
}

void PacsQueryDialog::setConnection(const PacsConnection& c) {
  host_->setText(QString::fromStdString(c.host));
  port_->setValue(c.port);
  calledAet_->setText(QString::fromStdString(c.calledAet));
  callingAet_->setText(QString::fromStdString(c.callingAet));
  timeout_->setValue(c.timeoutSeconds);
}

void PacsQueryDialog::setQuery(const QString& patientId, const QString& name, const QString& dateFrom,
                               const QString& dateTo) {
  patientId_->setText(patientId);
  name_->setText(name);
  dateFrom_->setText(dateFrom);
  dateTo_->setText(dateTo);
}

QString PacsQueryDialog::status() const { return status_->text(); }

void PacsQueryDialog::setBusy(bool busy, const QString& message) {
  busy_ = busy;
  search_->setEnabled(!busy);
  retrieve_->setEnabled(!busy && !studies_.empty());
  cancel_->setEnabled(busy);
  status_->setText(message);
}

void PacsQueryDialog::search() {
  if (busy_) return;
  const PacsConnection c = connection();
  PacsStudyQuery query;
  query.patientId = patientId_->text().trimmed().toStdString();
  query.patientName = name_->text().trimmed().toStdString();
  query.dateFrom = dateFrom_->text().trimmed().toStdString();
  query.dateTo = dateTo_->text().trimmed().toStdString();
  saveConnection();
  setBusy(true, "searching " + QString::fromStdString(c.label()));
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher] {
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    if (!outcome.error.isEmpty()) {
      setBusy(false, outcome.error);
      emit failed(outcome.error);
      return;
    }
    studies_ = outcome.studies;
    table_->setRowCount(int(studies_.size()));
    for (int row = 0; row < int(studies_.size()); ++row) {
      const PacsStudy& s = studies_[std::size_t(row)];
      QStringList modalities;
      for (const auto& m : s.modalities) modalities << QString::fromStdString(m);
      const QStringList cells = {QString::fromStdString(s.patientId), QString::fromStdString(s.patientName),
                                 QString::fromStdString(s.date), modalities.join(","),
                                 s.seriesCount < 0 ? "?" : QString::number(s.seriesCount),
                                 QString::fromStdString(s.description), QString::fromStdString(s.studyUid)};
      for (int col = 0; col < cells.size(); ++col) table_->setItem(row, col, new QTableWidgetItem(cells[col]));
    }
    setBusy(false, QString("%1 studies").arg(studies_.size()));
    emit searched(int(studies_.size()));
  });
  watcher->setFuture(QtConcurrent::run([c, query]() -> Outcome {
    try {
      return {findStudies(c, query), {}, {}};
    } catch (const std::exception& e) {
      return {{}, {}, QString::fromStdString(e.what())};
    }
  }));
}

void PacsQueryDialog::retrieve() {
  if (busy_ || studies_.empty()) return;
  std::set<int> rows;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows()) rows.insert(index.row());
  if (rows.empty())
    for (int row = 0; row < int(studies_.size()); ++row) rows.insert(row);
  std::vector<std::string> uids;
  std::set<std::string> patients;
  for (int row : rows) {
    uids.push_back(studies_[std::size_t(row)].studyUid);
    patients.insert(studies_[std::size_t(row)].patientId);
  }
  if (patients.size() > 1) {
    const QString message = "select the studies of one patient (a study folder holds one patient)";
    status_->setText(message);
    emit failed(message);
    return;
  }
  QString name;
  for (const auto& uid : uids) name += (name.isEmpty() ? "" : "+") + QString::fromStdString(uid);
  const QString folder = cacheFolder_ + "/" + name;
  const PacsConnection c = connection();
  saveConnection();
  auto progress = std::make_shared<DialogProgress>(QPointer<PacsQueryDialog>(this), progress_, status_);
  work_ = progress;
  progress_->setValue(0);
  setBusy(true, "retrieving");
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher] {
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    work_.reset();
    if (outcome.cancelled || !outcome.error.isEmpty()) {
      const QString message = outcome.cancelled ? "retrieve cancelled; the instances received are kept" : outcome.error;
      setBusy(false, message);
      emit failed(message);
      return;
    }
    retrieved_ = outcome.folder;
    setBusy(false, "retrieved into " + outcome.folder);
    emit retrieved(outcome.folder);
    accept();
  });
  watcher->setFuture(QtConcurrent::run([c, uids, folder, progress]() -> Outcome {
    try {
      for (const auto& uid : uids) {
        PacsRetrieveRequest request;
        request.studyUid = uid;
        request.outputFolder = folder.toStdString();
        PacsRetrieve(c, request).run(*progress);
      }
      return {{}, folder, {}};
    } catch (const Cancelled&) {
      Outcome outcome;
      outcome.cancelled = true;
      return outcome;
    } catch (const std::exception& e) {
      return {{}, {}, QString::fromStdString(e.what())};
    }
  }));
}

void PacsQueryDialog::cancelWork() {
  if (work_) work_->requestCancel();
}

} // namespace tv
