// `tumorvis pacs …` and `study import --from-pacs` against a real Orthanc on 127.0.0.1,
// started by this test on free ports (Testing/Pacs/OrthancServer) and loaded with the sample
// study by our own C-STORE. Expected values come from the sample's manifest (study.json) and
// its DICOM files, never from the PACS commands' own output. The tests run in this order in
// one process (one CTest entry): the later ones change the PACS (a stop, a stored SEG).
#include "Fixtures/TestFixtures.h"
#include "Pacs/OrthancServer.h"

#include "IO/StudyManifest.h"
#include "Pacs/StudyResultsStore.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <thread>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

struct PacsWorld {
  test::TempFolder folder;
  std::unique_ptr<test::OrthancServer> orthanc;
  nlohmann::json manifest; ///< the sample's study.json
  StudyManifest sample;
  int movePort = 0;
  std::string pacs() const { return orthanc->cliOptions(30); }
  std::string studyUid(int tp) const { return manifest.at("timepoints").at(tp).at("study_uid"); }
};
PacsWorld* world = nullptr;

test::CommandResult run(const std::string& arguments) { return test::runCommand("env -u DISPLAY " + kTumorvis + " " + arguments); }

/// The array `key` of a command's JSON output, as a list that outlives the parse.
std::vector<nlohmann::json> listOf(const std::string& out, const char* key) {
  return nlohmann::json::parse(out).at(key).get<std::vector<nlohmann::json>>();
}

/// The SOP instance UIDs of the DICOM files in `folder`, read from the files.
std::set<std::string> sopInstanceUids(const std::string& folder) {
  std::set<std::string> uids;
  for (const auto& entry : fs::directory_iterator(folder)) {
    DcmFileFormat file;
    if (file.loadFile(entry.path().c_str(), EXS_Unknown, EGL_noChange, 256).bad()) continue;
    OFString uid;
    file.getDataset()->findAndGetOFString(DCM_SOPInstanceUID, uid);
    uids.insert(uid.c_str());
  }
  return uids;
}

/// The names (without .dcm) of the files a retrieve wrote into one series folder.
std::set<std::string> retrievedUids(const std::string& folder) {
  std::set<std::string> uids;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".dcm") uids.insert(entry.path().stem().string());
  return uids;
}

std::size_t dicomFilesUnder(const std::string& folder) {
  std::size_t n = 0;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    n += it->is_regular_file(error) && it->path().extension() == ".dcm";
  return n;
}

std::size_t sampleInstances(int tp) {
  std::size_t n = 0;
  for (const auto& s : world->sample.timePoints[std::size_t(tp)].series) n += sopInstanceUids(s.folder).size();
  return n;
}

class PacsEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    world = new PacsWorld();
    ASSERT_EQ(run("sample-data " + world->folder / "sample").status, 0);
    world->sample = readStudyManifest(world->folder / "sample");
    std::ifstream(world->folder / "sample/study.json") >> world->manifest;
    world->movePort = test::freePort();
    fs::create_directories(world->folder / "orthanc");
    world->orthanc = std::make_unique<test::OrthancServer>(world->folder / "orthanc", "TVTESTPACS", "TUMORVIS",
                                                           world->movePort);
    world->orthanc->start();
    // The sample study goes in by our own C-STORE; the NIfTI masks and JSON beside the series
    // are listed as not DICOM and not sent.
    const auto stored = run("pacs store " + world->pacs() + " " + world->folder / "sample" + " --json");
    ASSERT_EQ(stored.status, 0) << stored.err;
    const auto json = nlohmann::json::parse(stored.out);
    ASSERT_EQ(json.at("stored").get<std::size_t>(), sampleInstances(0) + sampleInstances(1));
  }
  void TearDown() override {
    delete world; // stops Orthanc by its pid, removes its storage
    world = nullptr;
  }
};

const auto* const environment = ::testing::AddGlobalTestEnvironment(new PacsEnvironment);

} // namespace

TEST(PacsCli, Echo_of_the_running_PACS_exits_0) {
  const auto r = run("pacs echo " + world->pacs());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("answers C-ECHO"), std::string::npos) << r.out;
}

TEST(PacsCli, Find_by_patient_lists_both_visits_with_the_dates_and_uids_of_the_manifest) {
  const auto r = run("pacs find " + world->pacs() + " --patient " + world->sample.patientId + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto studies = nlohmann::json::parse(r.out).at("studies");
  ASSERT_EQ(studies.size(), 2u) << r.out;
  std::map<std::string, std::string> dateOf;
  for (const auto& s : studies) {
    EXPECT_EQ(s.at("patient_id"), world->sample.patientId);
    EXPECT_EQ(s.at("series"), 3);
    dateOf[s.at("study_uid")] = s.at("date");
  }
  for (int tp = 0; tp < 2; ++tp) EXPECT_EQ(dateOf[world->studyUid(tp)], world->sample.timePoints[std::size_t(tp)].date);
  const auto none = run("pacs find " + world->pacs() + " --patient NOBODY --json");
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_TRUE(nlohmann::json::parse(none.out).at("studies").empty());
}

TEST(PacsCli, Find_by_date_range_returns_only_the_visits_inside_it) {
  const std::string baseline = world->sample.timePoints[0].date, followUp = world->sample.timePoints[1].date;
  const auto between = [](const std::string& range) {
    const auto r = run("pacs find " + world->pacs() + " --date " + range + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    std::set<std::string> uids;
    for (const auto& s : listOf(r.out, "studies")) uids.insert(s.at("study_uid"));
    return uids;
  };
  EXPECT_EQ(between(baseline + "-" + baseline), std::set<std::string>{world->studyUid(0)});
  EXPECT_EQ(between(std::to_string(std::stol(baseline) + 1) + "-"), std::set<std::string>{world->studyUid(1)});
  EXPECT_EQ(between("-" + followUp), (std::set<std::string>{world->studyUid(0), world->studyUid(1)}));
  EXPECT_TRUE(between("19000101-19001231").empty());
  EXPECT_EQ(run("pacs find " + world->pacs() + " --date 20260231x").status, 2);
}

TEST(PacsCli, Find_in_a_study_lists_its_series_with_their_instance_counts) {
  const auto r = run("pacs find " + world->pacs() + " --study " + world->studyUid(0) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  std::map<std::string, int> counts;
  for (const auto& s : listOf(r.out, "series")) counts[s.at("series_uid")] = s.at("instances");
  ASSERT_EQ(counts.size(), 3u) << r.out;
  for (const auto& s : world->sample.timePoints[0].series) EXPECT_EQ(counts[s.uid], int(sopInstanceUids(s.folder).size())) << s.uid;
}

TEST(PacsCli, Study_import_from_the_PACS_gives_the_study_of_the_manifest) {
  const std::string cache = world->folder / "cache", study = world->folder / "imported";
  const auto r = run("study import --from-pacs " + world->studyUid(0) + " --from-pacs " + world->studyUid(1) + " " +
                     world->pacs() + " --cache " + cache + " -o " + study + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const StudyManifest imported = readStudyManifest(study);
  EXPECT_EQ(imported.patientId, world->sample.patientId);
  for (std::size_t tp = 0; tp < 2; ++tp) {
    EXPECT_EQ(imported.timePoints[tp].date, world->sample.timePoints[tp].date);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& expected = world->sample.timePoints[tp].series[k];
      EXPECT_EQ(imported.timePoints[tp].series[k].uid, expected.uid) << tp << " " << k;
      // Every instance came over, in its series' folder, named by its SOP instance UID.
      const std::string retrieved =
          cache + "/" + world->studyUid(0) + "+" + world->studyUid(1) + "/" + expected.uid;
      EXPECT_EQ(retrievedUids(retrieved), sopInstanceUids(expected.folder)) << expected.uid;
      EXPECT_EQ(sopInstanceUids(imported.timePoints[tp].series[k].folder), sopInstanceUids(expected.folder));
    }
  }
}

TEST(PacsCli, Get_of_one_series_writes_only_that_series) {
  const auto& pet = world->sample.timePoints[1].series[SeriesPet];
  const std::string out = world->folder / "one-series";
  const auto r = run("pacs get " + world->pacs() + " --study " + world->studyUid(1) + " --series " + pet.uid + " -o " +
                     out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("received"), sopInstanceUids(pet.folder).size());
  std::vector<std::string> folders;
  for (const auto& entry : fs::directory_iterator(out)) folders.push_back(entry.path().filename());
  EXPECT_EQ(folders, std::vector<std::string>{pet.uid});
  EXPECT_EQ(retrievedUids(out + "/" + pet.uid), sopInstanceUids(pet.folder));
}

TEST(PacsCli, Get_with_move_to_receives_the_series_on_the_listening_port_only_for_the_move) {
  const auto& t2 = world->sample.timePoints[0].series[SeriesT2];
  const std::string out = world->folder / "moved";
  const auto r = run("pacs get " + world->pacs() + " --study " + world->studyUid(0) + " --series " + t2.uid + " -o " +
                     out + " --move-to TUMORVIS --listen " + std::to_string(world->movePort));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(retrievedUids(out + "/" + t2.uid), sopInstanceUids(t2.folder));
  // Nothing listens once the command is done: the port can be bound again.
  EXPECT_EQ(run("pacs echo --host 127.0.0.1 --port " + std::to_string(world->movePort) + " --called-aet TUMORVIS --timeout 2").status, 2);
}

TEST(PacsCli, A_PACS_that_is_down_fails_in_one_line_with_exit_2_within_the_timeout) {
  const int port = test::freePort();
  const auto start = std::chrono::steady_clock::now();
  const auto r = run("pacs get --host 127.0.0.1 --port " + std::to_string(port) + " --called-aet TVTESTPACS --timeout 3 --study " +
                     world->studyUid(0) + " -o " + world->folder / "down");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("connection refused"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << r.err;
  EXPECT_LT(seconds, 3.0 + 2.0);
  EXPECT_FALSE(fs::exists(world->folder / "down"));
}

TEST(PacsCli, A_PACS_that_accepts_the_connection_but_never_answers_times_out) {
  // A listening socket that never accepts or answers: TCP connects, the association never comes.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(fd, 4), 0);
  ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size), 0);
  const auto start = std::chrono::steady_clock::now();
  const auto r = run("pacs find --host 127.0.0.1 --port " + std::to_string(ntohs(address.sin_port)) +
                     " --called-aet SILENT --timeout 2 --patient X");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::close(fd);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("no answer within 2 s"), std::string::npos) << r.err;
  EXPECT_GE(seconds, 1.5);
  EXPECT_LT(seconds, 2.0 + 3.0);
}

TEST(PacsCli, Incomplete_or_contradictory_options_exit_2_before_any_network_traffic) {
  for (const std::string args : {"pacs", "pacs ping", "pacs echo --port 104 --called-aet X", "pacs echo --host h --called-aet X",
                                 "pacs get --host h --port 104 --called-aet X -o out", // no --study
                                 "pacs get --host h --port 104 --called-aet X --study 1.2 -o out --move-to AET", // no --listen
                                 "pacs find --host h --port 104 --called-aet X --date 20260301-20260101",
                                 "pacs find --host h --port 104 --called-aet X --modality XA",
                                 "pacs echo --host h --port 104 --called-aet X --timeout 0",
                                 "pacs store --host h --port 104 --called-aet X",
                                 "study import --from-pacs 1.2.3 -o out"}) { // no PACS options
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(test::lineCount(r.err), 1u) << args << ": " << r.err;
  }
}

TEST(PacsCli, A_wrong_called_AE_title_is_rejected_with_the_PACS_reason_and_exit_2) {
  const auto r = run("pacs echo --host 127.0.0.1 --port " + std::to_string(world->orthanc->dicomPort()) +
                     " --called-aet NOTTHEPACS --calling-aet TUMORVIS --timeout 10");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("association rejected"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Called AE Title Not Recognized"), std::string::npos) << r.err;
  // Bad connection options are refused before any network traffic.
  EXPECT_EQ(run("pacs echo --host 127.0.0.1 --port 70000 --called-aet X").status, 2);
  EXPECT_EQ(run("pacs echo --host 127.0.0.1 --port 104 --called-aet ABCDEFGHIJKLMNOPQ").status, 2);
  EXPECT_EQ(run("pacs get " + world->pacs() + " --study ../../etc -o " + world->folder / "x").status, 2);
}

TEST(PacsCli, A_transfer_cut_midway_keeps_the_files_and_the_next_get_fetches_only_the_rest) {
  const std::string out = world->folder / "cut";
  const std::size_t total = sampleInstances(0);
  test::CommandResult first;
  std::thread get([&] { first = run("pacs get " + world->pacs() + " --study " + world->studyUid(0) + " -o " + out); });
  // Stop the PACS once a few instances are on disk.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (dicomFilesUnder(out) < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  world->orthanc->stop(true);
  get.join();
  const std::size_t kept = dicomFilesUnder(out);
  ASSERT_LT(kept, total) << "the transfer ended before the PACS was stopped";
  EXPECT_GE(kept, 5u);
  EXPECT_EQ(first.status, 2) << first.err;
  EXPECT_EQ(test::lineCount(first.err), 1u) << first.err;
  EXPECT_NE(first.err.find("transfer broken with " + std::to_string(total - kept) + " of " + std::to_string(total) +
                           " instances missing"),
            std::string::npos)
      << first.err;

  world->orthanc->start(); // the same storage: the PACS still holds the study
  const auto second = run("pacs get " + world->pacs() + " --study " + world->studyUid(0) + " -o " + out + " --json");
  ASSERT_EQ(second.status, 0) << second.err;
  const auto json = nlohmann::json::parse(second.out);
  EXPECT_EQ(json.at("already_present"), kept);
  EXPECT_EQ(json.at("received"), total - kept);
  for (const auto& s : world->sample.timePoints[0].series) EXPECT_EQ(retrievedUids(out + "/" + s.uid), sopInstanceUids(s.folder));
}

TEST(PacsCli, Ctrl_C_during_a_get_exits_130_keeping_and_counting_the_files_received) {
  const std::string out = world->folder / "interrupted", pidFile = world->folder / "get.pid";
  const std::size_t total = sampleInstances(1);
  test::CommandResult first;
  std::thread get([&] {
    first = test::runCommand("sh -c 'echo $$ > " + pidFile + "; exec env -u DISPLAY " + kTumorvis + " pacs get " +
                             world->pacs() + " --study " + world->studyUid(1) + " -o " + out + "'");
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (dicomFilesUnder(out) < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(std::stoi(test::readText(pidFile)), SIGINT);
  get.join();
  const std::size_t kept = dicomFilesUnder(out);
  ASSERT_LT(kept, total) << "the transfer ended before the interrupt";
  EXPECT_EQ(first.status, 130) << first.err;
  EXPECT_NE(first.err.find("kept the " + std::to_string(kept) + " of " + std::to_string(total) + " instances"),
            std::string::npos)
      << first.err;
  // Every file kept is whole: the next get takes them as they are and fetches only the rest.
  const auto second = run("pacs get " + world->pacs() + " --study " + world->studyUid(1) + " -o " + out + " --json");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(nlohmann::json::parse(second.out).at("received"), total - kept);
}

TEST(PacsCli, A_stored_SEG_export_is_found_in_its_study_on_the_PACS) {
  const std::string seg = world->folder / "tp1-seg.dcm";
  ASSERT_EQ(run("seg export " + world->folder / "sample/truth/index_reference.nii.gz" + " --reference " +
                world->sample.timePoints[0].series[SeriesT1].folder + " -o " + seg).status, 0);
  DcmFileFormat file;
  ASSERT_TRUE(file.loadFile(seg.c_str()).good());
  OFString segSeries;
  file.getDataset()->findAndGetOFString(DCM_SeriesInstanceUID, segSeries);

  const auto stored = run("pacs store " + world->pacs() + " " + seg + " --json");
  ASSERT_EQ(stored.status, 0) << stored.err;
  const auto instances = nlohmann::json::parse(stored.out).at("instances");
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_EQ(instances[0].at("status"), 0);

  const auto found = run("pacs find " + world->pacs() + " --study " + world->studyUid(0) + " --json");
  ASSERT_EQ(found.status, 0) << found.err;
  std::map<std::string, std::string> modalityOf;
  for (const auto& s : listOf(found.out, "series")) modalityOf[s.at("series_uid")] = s.at("modality");
  EXPECT_EQ(modalityOf.size(), 4u);
  EXPECT_EQ(modalityOf[segSeries.c_str()], "SEG");
}

TEST(PacsCli, Send_results_stores_one_SEG_per_time_point_in_the_baseline_study) {
  // What File -> Send results to PACS runs, with the sample's true transforms instead of registering.
  PacsConnection connection{"127.0.0.1", world->orthanc->dicomPort(), world->orthanc->aeTitle(), "TUMORVIS", 30};
  const auto outcomes = storeStudyResults(connection, world->folder / "sample", world->folder / "sample/truth",
                                          world->folder / "outbox");
  ASSERT_EQ(outcomes.size(), 2u);
  std::set<std::string> uids;
  for (const auto& o : outcomes) {
    EXPECT_TRUE(o.sent()) << o.file << ": " << o.message;
    uids.insert(o.sopInstanceUid);
  }
  EXPECT_EQ(uids.size(), 2u);
  const auto found = run("pacs find " + world->pacs() + " --study " + world->studyUid(0) + " --json");
  ASSERT_EQ(found.status, 0) << found.err;
  std::size_t segSeries = 0;
  for (const auto& s : listOf(found.out, "series"))
    segSeries += s.at("modality") == "SEG";
  EXPECT_GE(segSeries, 2u); // the CLI's export above and these two (time point 2's is a series of its own)
}
