// File → Query PACS under the offscreen Qt platform against a real Orthanc (started here on
// free loopback ports): the dialog finds the study a small synthetic series belongs to,
// retrieves it off the UI thread into the cache folder, keeps the connection in the settings,
// and shows the PACS's reason when the association is rejected.
#include "Fixtures/TestFixtures.h"
#include "Pacs/OrthancServer.h"

#include "IO/DicomSeriesWriter.h"
#include "Pacs/PacsStore.h"
#include "PacsQueryDialog.h"

#include <QApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;
using namespace tv;

namespace {

struct DialogWorld {
  test::TempFolder folder;
  std::unique_ptr<test::OrthancServer> orthanc;
  DicomWriteOptions written;
  std::set<std::string> files; ///< SOP instance UIDs written
};
DialogWorld* world = nullptr;

PacsConnection pacs() {
  return {"127.0.0.1", world->orthanc->dicomPort(), world->orthanc->aeTitle(), "TUMORVIS", 20};
}

class DialogEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    world = new DialogWorld();
    fs::create_directories(world->folder / "orthanc");
    world->orthanc = std::make_unique<test::OrthancServer>(world->folder / "orthanc", "TVDIALOGPACS", "TUMORVIS",
                                                           test::freePort());
    world->orthanc->start();
    DicomWriteOptions& o = world->written;
    o.patientId = "TV-DIALOG-7";
    o.studyDate = o.seriesDate = "20251224";
    o.uidSeed = "pacs-dialog-test";
    o.studyInstanceUid = "1.2.826.0.1.3680043.10.77.1";
    o.seriesInstanceUid = "1.2.826.0.1.3680043.10.77.1.1";
    writeDicomSeries(test::makeVolume(test::makeGeometry(8, 8, 5), [](std::size_t i, std::size_t j, std::size_t k) {
                       return float(i + 2 * j + 3 * k);
                     }),
                     world->folder / "series", o);
    const auto outcomes = storeToPacs(pacs(), {world->folder / "series"});
    for (const auto& outcome : outcomes) {
      ASSERT_TRUE(outcome.sent()) << outcome.file << " " << outcome.message;
      world->files.insert(outcome.sopInstanceUid);
    }
    ASSERT_EQ(world->files.size(), 5u);
  }
  void TearDown() override {
    delete world;
    world = nullptr;
  }
};

const auto* const environment = ::testing::AddGlobalTestEnvironment(new DialogEnvironment);

} // namespace

TEST(PacsQueryDialog, Search_then_retrieve_brings_the_study_into_the_cache_folder) {
  PacsQueryDialog dialog(QString::fromStdString(world->folder / "cache"));
  dialog.setConnection(pacs());
  dialog.setQuery("TV-DIALOG-7", "", "20251201", "20251231");
  QSignalSpy searched(&dialog, &PacsQueryDialog::searched);
  dialog.search();
  ASSERT_TRUE(searched.wait(30000)) << dialog.status().toStdString();
  ASSERT_EQ(dialog.table()->rowCount(), 1);
  EXPECT_EQ(dialog.table()->item(0, 6)->text().toStdString(), world->written.studyInstanceUid);
  EXPECT_EQ(dialog.table()->item(0, 2)->text(), "20251224");

  QSignalSpy retrieved(&dialog, &PacsQueryDialog::retrieved);
  dialog.retrieve();
  EXPECT_TRUE(dialog.busy()); // the UI thread is free while the instances arrive
  ASSERT_TRUE(retrieved.wait(30000)) << dialog.status().toStdString();
  const std::string folder = dialog.retrievedFolder().toStdString();
  EXPECT_EQ(folder, world->folder / "cache" + "/" + world->written.studyInstanceUid);
  std::set<std::string> uids;
  for (const auto& entry : fs::directory_iterator(folder + "/" + world->written.seriesInstanceUid))
    uids.insert(entry.path().stem().string());
  EXPECT_EQ(uids, world->files);
  EXPECT_EQ(dialog.result(), QDialog::Accepted);
}

TEST(PacsQueryDialog, The_connection_is_kept_in_the_settings_for_the_next_dialog) {
  {
    PacsQueryDialog dialog(QString::fromStdString(world->folder / "cache"));
    dialog.setConnection(pacs());
    QSignalSpy searched(&dialog, &PacsQueryDialog::searched);
    dialog.search();
    ASSERT_TRUE(searched.wait(30000));
  }
  const PacsConnection kept = PacsQueryDialog::savedConnection();
  EXPECT_EQ(kept.port, world->orthanc->dicomPort());
  EXPECT_EQ(kept.calledAet, "TVDIALOGPACS");
  PacsQueryDialog next(QString::fromStdString(world->folder / "cache"));
  EXPECT_EQ(next.connection().port, world->orthanc->dicomPort());
}

TEST(PacsQueryDialog, A_rejected_association_shows_the_PACS_reason_and_no_result) {
  PacsQueryDialog dialog(QString::fromStdString(world->folder / "cache"));
  PacsConnection wrong = pacs();
  wrong.calledAet = "NOTTHEPACS";
  dialog.setConnection(wrong);
  QSignalSpy failed(&dialog, &PacsQueryDialog::failed);
  dialog.search();
  ASSERT_TRUE(failed.wait(30000));
  EXPECT_NE(dialog.status().toStdString().find("Called AE Title Not Recognized"), std::string::npos)
      << dialog.status().toStdString();
  EXPECT_EQ(dialog.table()->rowCount(), 0);
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  test::TempFolder settings; // the user's own settings are never touched
  qputenv("XDG_CONFIG_HOME", QByteArray::fromStdString(settings.path()));
  QCoreApplication::setOrganizationName("tumorvis-test");
  QCoreApplication::setApplicationName("pacs-dialog-test");
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
