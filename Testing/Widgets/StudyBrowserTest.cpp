// The study browser of File → Import DICOM folder: it shows each series under its date with
// the role found in its headers, imports exactly what it shows, and keeps a conflict in view
// instead of guessing.
#include "Fixtures/TestFixtures.h"

#include "IO/DicomSeriesWriter.h"
#include "IO/StudyManifest.h"
#include "StudyBrowserDialog.h"

#include <QComboBox>
#include <QTreeWidget>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <gtest/gtest.h>

using namespace tv;

namespace {

/// A series of 4 slices with the given description and date; TR/TE set when `tr` > 0.
std::string writeSeries(const std::string& folder, const std::string& modality, const std::string& description,
                        const std::string& date, double tr, double te, int number) {
  DicomWriteOptions o;
  o.modality = modality;
  if (modality == "PT") o.sopClassUid = "1.2.840.10008.5.1.4.1.1.128";
  o.seriesDescription = description;
  o.studyDate = o.seriesDate = date;
  o.uidSeed = "browser-test/" + std::to_string(number);
  o.seriesInstanceUid = "1.2.826.0.1.3680043.10.3." + std::to_string(number);
  o.fileNamePrefix = "S" + std::to_string(number) + "_";
  o.extraAttributes = [tr, te](DcmItem& ds, int) {
    if (tr <= 0) return;
    ds.putAndInsertString(DCM_RepetitionTime, std::to_string(tr).c_str());
    ds.putAndInsertString(DCM_EchoTime, std::to_string(te).c_str());
  };
  writeDicomSeries(test::makeVolume(test::makeGeometry(6, 6, 4), [](std::size_t i, std::size_t, std::size_t) { return float(i); }),
                   folder, o);
  return o.seriesInstanceUid;
}

QTreeWidgetItem* seriesItem(QTreeWidget* tree, const std::string& uid) {
  for (int d = 0; d < tree->topLevelItemCount(); ++d)
    for (int c = 0; c < tree->topLevelItem(d)->childCount(); ++c)
      if (tree->topLevelItem(d)->child(c)->text(5).toStdString() == uid) return tree->topLevelItem(d)->child(c);
  return nullptr;
}

} // namespace

TEST(StudyBrowser, Shows_every_series_under_its_date_with_the_role_from_its_headers) {
  test::TempFolder archive;
  const std::string t1 = writeSeries(archive.path(), "MR", "sag", "20240101", 500, 15, 1);
  writeSeries(archive.path(), "MR", "ax", "20240101", 5000, 100, 2);
  writeSeries(archive.path(), "PT", "pet", "20240101", 0, 0, 3);
  writeSeries(archive.path(), "MR", "sag", "20240601", 500, 15, 4);
  writeSeries(archive.path(), "MR", "ax", "20240601", 5000, 100, 5);
  writeSeries(archive.path(), "PT", "pet", "20240601", 0, 0, 6);
  StudyBrowserDialog browser(scanImportCandidates(archive.path()));
  QTreeWidget* tree = browser.tree();
  ASSERT_EQ(tree->topLevelItemCount(), 2);
  EXPECT_EQ(tree->topLevelItem(0)->text(0), "20240101");
  EXPECT_EQ(tree->topLevelItem(0)->checkState(0), Qt::Checked);
  EXPECT_EQ(tree->topLevelItem(1)->childCount(), 3);
  QTreeWidgetItem* item = seriesItem(tree, t1);
  ASSERT_NE(item, nullptr);
  auto* role = qobject_cast<QComboBox*>(tree->itemWidget(item, 1));
  ASSERT_NE(role, nullptr);
  EXPECT_EQ(role->currentText(), "T1"); // TR 500, TE 15
  EXPECT_NE(item->text(4).indexOf("TR 500 ms"), -1) << item->text(4).toStdString();

  browser.accept();
  EXPECT_EQ(browser.result(), QDialog::Accepted) << browser.problem().toStdString();
  EXPECT_EQ(browser.plan().timePoints[0].series[SeriesT1]->series.seriesInstanceUid, t1);
}

TEST(StudyBrowser, A_role_conflict_stays_in_the_dialog_until_the_user_settles_it) {
  test::TempFolder archive;
  writeSeries(archive.path(), "MR", "sag", "20240101", 500, 15, 1);
  const std::string t2 = writeSeries(archive.path(), "MR", "ax", "20240101", 5000, 100, 2);
  writeSeries(archive.path(), "PT", "pet", "20240101", 0, 0, 3);
  writeSeries(archive.path(), "MR", "sag", "20240601", 500, 15, 4);
  writeSeries(archive.path(), "MR", "ax", "20240601", 5000, 100, 5);
  writeSeries(archive.path(), "PT", "pet", "20240601", 0, 0, 6);
  StudyBrowserDialog browser(scanImportCandidates(archive.path()));
  ASSERT_TRUE(browser.setRole(QString::fromStdString(t2), "T1"));
  browser.accept();
  EXPECT_NE(browser.result(), QDialog::Accepted);
  EXPECT_NE(browser.problem().indexOf("2 T1 candidates"), -1) << browser.problem().toStdString();
  ASSERT_TRUE(browser.setRole(QString::fromStdString(t2), "T2"));
  ASSERT_TRUE(browser.setDateChecked("20240601", false));
  browser.accept();
  EXPECT_NE(browser.result(), QDialog::Accepted);
  EXPECT_NE(browser.problem().indexOf("two dates"), -1) << browser.problem().toStdString();
  ASSERT_TRUE(browser.setDateChecked("20240601", true));
  browser.accept();
  EXPECT_EQ(browser.result(), QDialog::Accepted) << browser.problem().toStdString();
  EXPECT_EQ(browser.plan().timePoints[1].date, "20240601");
}
