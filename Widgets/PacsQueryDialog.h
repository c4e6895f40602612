#pragma once
/// File → Query PACS: the connection (host, port, called and calling AE title, timeout; kept in
/// QSettings under "pacs/"), a search by patient ID, name and date range, the matching studies
/// in a table, and Retrieve of the selected studies (the visits of one patient) into one
/// folder with a progress bar and Cancel. Searches and retrieves run off the UI thread
/// (Logic/Pacs); the dialog accepts when the retrieve is complete, and retrievedFolder() is
/// then what the study browser opens.
#include "Pacs/PacsConnection.h"
#include "Pacs/PacsQuery.h"

#include <QDialog>
#include <QString>

#include <atomic>
#include <memory>
#include <vector>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace tv {

class ProgressReporter;

class PacsQueryDialog : public QDialog {
  Q_OBJECT
public:
  /// `cacheFolder`: retrieves go to CACHE/STUDY_UID[+STUDY_UID...].
  explicit PacsQueryDialog(const QString& cacheFolder, QWidget* parent = nullptr);
  ~PacsQueryDialog() override;

  /// The connection in the fields / as last kept in the settings.
  PacsConnection connection() const;
  static PacsConnection savedConnection();
  void setConnection(const PacsConnection& connection);
  /// For tests and scripts: the search fields (dates YYYYMMDD, either may be empty).
  void setQuery(const QString& patientId, const QString& name, const QString& dateFrom, const QString& dateTo);

  const std::vector<PacsStudy>& studies() const { return studies_; }
  QTableWidget* table() const { return table_; }
  QString retrievedFolder() const { return retrieved_; }
  QString status() const;
  bool busy() const { return busy_; }

public slots:
  /// C-FIND with the fields; emits searched() or failed().
  void search();
  /// C-GET of the selected rows (all rows when none is selected); emits retrieved() and
  /// accepts, or failed() and stays open with the files kept.
  void retrieve();
  /// Asks the running retrieve to stop (the files received are kept).
  void cancelWork();

signals:
  void searched(int count);
  void retrieved(const QString& folder);
  void failed(const QString& message);

private:
  void setBusy(bool busy, const QString& message);
  void saveConnection() const;

  QString cacheFolder_;
  QLineEdit *host_, *calledAet_, *callingAet_, *patientId_, *name_, *dateFrom_, *dateTo_;
  QSpinBox *port_, *timeout_;
  QTableWidget* table_;
  QProgressBar* progress_;
  QLabel* status_;
  QPushButton *search_, *retrieve_, *cancel_;
  std::vector<PacsStudy> studies_;
  QString retrieved_;
  bool busy_ = false;
  std::shared_ptr<ProgressReporter> work_;
};

} // namespace tv
