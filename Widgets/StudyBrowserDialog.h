#pragma once
/// File → Import DICOM folder: the image series of an archive folder as dates → series, with
/// the role each was given from its headers (editable: T1, T2, PET or none), modality,
/// description, size and the reason; the two checked dates are the time points. Import plans
/// the study with exactly what the dialog shows; a conflict left (two T1 on a date, no PET)
/// is shown in the dialog, which stays open, so nothing is guessed silently.
#include "IO/StudyImport.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace tv {

class StudyBrowserDialog : public QDialog {
  Q_OBJECT
public:
  explicit StudyBrowserDialog(ImportCandidates candidates, QWidget* parent = nullptr);

  /// The choices as import options: patient, the two checked dates, every series' role.
  StudyImportOptions options() const;
  /// The plan of the last successful accept().
  const StudyImportPlan& plan() const { return plan_; }

  /// For tests and scripts: set a series' role ("T1", "T2", "PET", "none"); false if unknown.
  bool setRole(const QString& seriesUid, const QString& role);
  /// For tests: check or uncheck a date; false if the patient has no such date.
  bool setDateChecked(const QString& date, bool checked);
  QTreeWidget* tree() const { return tree_; }
  QString problem() const;

public slots:
  void accept() override;

private:
  void showPatient(int index);
  QComboBox* roleBox(QTreeWidgetItem* item) const;

  ImportCandidates candidates_;
  StudyImportPlan plan_;
  QComboBox* patient_;
  QTreeWidget* tree_;
  QLabel* problem_;
};

} // namespace tv
