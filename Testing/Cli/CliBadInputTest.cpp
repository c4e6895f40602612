// Bad input through the real tumorvis command, with the exact inputs of issue 14: exit 2,
// one line on stderr naming the option or file, no output written, no hang, no abort.
#include "Fixtures/TestFixtures.h"

#include "IO/DicomSeriesWriter.h"
#include "IO/NiftiIO.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace tv;

namespace {

const std::string kTumorvis = TUMORVIS_EXECUTABLE;

/// Runs tumorvis with `arguments` (and `environment`, "NAME=VALUE ..."), killed after 60 s so
/// a hang fails instead of blocking.
test::CommandResult runBounded(const std::string& arguments, const std::string& environment = "") {
  return test::runCommand("env " + environment + " timeout -s KILL 60 " + kTumorvis + " " + arguments);
}

/// Expects exit 2, one stderr line containing `named`, and `output` (if given) not written.
void expectRefused(const std::string& arguments, const std::string& named, const std::string& output = "",
                   const std::string& environment = "") {
  SCOPED_TRACE(arguments);
  const test::CommandResult r = runBounded(arguments, environment);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << "stderr '" << r.err << "' does not name '" << named << "'";
  if (!output.empty()) {
    EXPECT_FALSE(fs::exists(output));
  }
}

/// A small head-like volume: a bright ball in a dark box.
void writeBall(const std::string& path) {
  ImageF v(test::makeGeometry(16, 16, 16), 0.f);
  for (std::size_t k = 0; k < 16; ++k)
    for (std::size_t j = 0; j < 16; ++j)
      for (std::size_t i = 0; i < 16; ++i) v.at(i, j, k) = std::hypot(i - 7.5, j - 7.5, k - 7.5) < 6 ? 200.f : 0.f;
  writeNifti(v, path);
}

} // namespace

TEST(CliNumbers, Render_refuses_non_finite_and_out_of_range_numbers_naming_the_option) {
  test::TempFolder folder;
  const std::string volume = folder / "ball.nii.gz", out = folder / "out.png";
  writeBall(volume);
  const std::string render = "render --volume " + volume + " -o " + out + " ";
  const std::pair<const char*, const char*> cases[] = {
      {"--view nan,nan", "--view"},
      {"--view inf,0", "--view"},
      {"--zoom nan", "--zoom"},
      {"--zoom 0", "--zoom"},
      {"--light nan,0", "--light"},
      {"--threads 0", "--threads"},
      {"--threads -1", "--threads"},
      {"--threads nan", "--threads"},
      {"--early-termination 0", "--early-termination"},
      {"--early-termination 5", "--early-termination"},
      {"--early-termination nan", "--early-termination"},
      {"--orbit 2.5", "--orbit"},
      {"--orbit 0", "--orbit"},
      {"--size 64.7x64.2", "--size"},
      {"--size 1e20x1e20", "--size"},
      {"--size 0x10", "--size"},
      {"--size 16384x16384", "--size"},
      {"--step nan", "--step"},
      {"--step 0", "--step"},
      {"--step -1", "--step"},
  };
  for (const auto& [option, named] : cases) expectRefused(render + option, named, out);
  // Frame buffers beyond the memory limit are refused before allocating (48 bytes a pixel:
  // 4096 x 4096 needs 768 MiB, more than the 64 MiB allowed here).
  expectRefused(render + "--size 4096x4096", "--size 4096x4096", out, "TUMORVIS_MEMORY_LIMIT_MB=64");
}

TEST(CliNumbers, Register_ellipsoids_compare_and_bench_refuse_bad_numbers_naming_the_option) {
  test::TempFolder folder;
  const std::string volume = folder / "ball.nii.gz";
  writeBall(volume);
  for (const char* samples : {"0", "nan", "-5", "2.5"})
    expectRefused("register --fixed " + volume + " --moving " + volume + " -o " + folder / "t.tfm --samples " + samples, "--samples",
                  folder / "t.tfm");
  ImageU8 mask(test::makeGeometry(8, 8, 8), 0);
  mask.at(3, 3, 3) = mask.at(4, 3, 3) = 1;
  writeNifti(mask, folder / "mask.nii.gz");
  for (const char* tolerance : {"-1", "nan", "0"})
    expectRefused("ellipsoids " + folder / "mask.nii.gz --tolerance " + tolerance, "--tolerance");
  // compare checks its numbers before loading the study, so no study is needed to reach them.
  const std::string compare = "compare --study " + folder.path() + " -o " + folder / "c-";
  expectRefused(compare + " --lens nan,0,0,5", "--lens", folder / "c-tcv.png");
  expectRefused(compare + " --lens 0,0,0,0", "--lens", folder / "c-tcv.png");
  expectRefused(compare + " --timepoint 3", "--timepoint", folder / "c-tcv.png");
  expectRefused(compare + " --timepoint nan", "--timepoint", folder / "c-tcv.png");
  expectRefused(compare + " --size nan", "--size", folder / "c-tcv.png");
  expectRefused("bench accuracy --size nan", "--size");
  expectRefused("bench registration --study " + folder.path() + " --samples -5", "--samples");
}

TEST(CliTransferFunctions, Unsorted_or_duplicate_x_and_colours_outside_0_1_exit_2_naming_the_point) {
  test::TempFolder folder;
  const std::string volume = folder / "ball.nii.gz", out = folder / "out.png";
  writeBall(volume);
  const std::pair<const char*, const char*> cases[] = {
      {R"({"color": [[0, 1, 1, 1]], "opacity": [[0, 0], [200, 1], [100, 0.5]]})", "opacity point 3"},
      {R"({"color": [[0, 1, 1, 1]], "opacity": [[0, 0], [0, 1]]})", "opacity point 2"},
      {R"({"color": [[0, 1, 1, 1], [100, 1.5, 0, 0]], "opacity": [[0, 0], [200, 1]]})", "colour point 2"},
      {R"({"color": [[0, -0.1, 0, 0]], "opacity": [[0, 0], [200, 1]]})", "colour point 1"},
      {R"({"color": [[0, 1, 1, 1]], "opacity": [[0, 0], [200, "x"]]})", "opacity point 2"},
  };
  int n = 0;
  for (const auto& [tf, named] : cases) {
    const std::string path = folder / ("tf" + std::to_string(n++) + ".json");
    std::ofstream(path) << tf;
    expectRefused("render --volume " + volume + " --tf " + path + " --size 16x16 -o " + out, named, out);
  }
}

TEST(CliStats, An_image_that_is_not_a_tumor_index_and_a_truncated_index_exit_2) {
  test::TempFolder folder;
  ImageF t1(test::makeGeometry(8, 8, 8), 0.f);
  t1.at(2, 3, 4) = 200.f; // a T1 value, beyond the six index bits
  writeNifti(t1, folder / "t1.nii");
  expectRefused("stats " + folder / "t1.nii", "not a tumor index");
  // The issue's index cut to 50 %: stats printed 154 T1 voxels instead of 715, exit 0.
  ImageU8 index(test::makeGeometry(16, 16, 16), 1);
  writeNifti(index, folder / "index.nii");
  fs::resize_file(folder / "index.nii", 352 + 16 * 16 * 16 / 2);
  expectRefused("stats " + folder / "index.nii", folder / "index.nii");
  expectRefused("stats " + folder / "index.nii --json", "truncated");
}

TEST(CliGeometry, Info_and_convert_refuse_a_NaN_pixdim_and_write_nothing) {
  test::TempFolder folder;
  writeBall(folder / "ball.nii");
  {
    std::fstream f(folder / "ball.nii", std::ios::in | std::ios::out | std::ios::binary);
    const float nan = std::nanf("");
    f.seekp(80); // pixdim[1] of the NIfTI-1 header
    f.write(reinterpret_cast<const char*>(&nan), sizeof nan);
  }
  expectRefused("info " + folder / "ball.nii --json", "pixdim[1]");
  expectRefused("convert " + folder / "ball.nii -o " + folder / "out.nii.gz", "pixdim[1]", folder / "out.nii.gz");
}

TEST(CliRegister, Outputs_are_checked_before_registering_and_an_old_transform_survives_a_refusal) {
  test::TempFolder folder;
  writeBall(folder / "ball.nii.gz");
  // The fixed image does not exist: an output checked first is what the message names.
  expectRefused("register --fixed " + folder / "missing.nii.gz --moving " + folder / "ball.nii.gz -o " + folder / "no/such/t.tfm",
                folder / "no/such/t.tfm");
  expectRefused("register --fixed " + folder / "missing.nii.gz --moving " + folder / "ball.nii.gz -o " + folder / "t.png", "t.png");
  std::ofstream(folder / "old.tfm") << "the old transform\n";
  expectRefused("register --fixed " + folder / "ball.nii.gz --moving " + folder / "ball.nii.gz -o " + folder / "old.tfm --resampled " +
                    folder / "no/such/r.nii.gz",
                "r.nii.gz");
  std::ifstream in(folder / "old.tfm");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "the old transform");
}

TEST(CliSkeleton, A_mask_that_cannot_be_read_leaves_no_output) {
  test::TempFolder folder;
  std::ofstream(folder / "mask.nii") << "not a NIfTI file";
  expectRefused("skeleton " + folder / "mask.nii -o " + folder / "s.nii.gz", folder / "mask.nii", folder / "s.nii.gz");
}

TEST(CliCancel, An_interrupted_orbit_says_how_many_frames_it_kept_and_keeps_exactly_those) {
  test::TempFolder folder;
  writeBall(folder / "ball.nii.gz");
  // Interrupt once the first frame is on disk (an event, not a delay): 3600 frames take minutes.
  const std::string script = "timeout -s KILL 120 " + kTumorvis + " render --volume " + folder / "ball.nii.gz --size 128x128 --orbit 3600 -o " +
                             folder / "orbit.png & pid=$!; while [ ! -e " + folder / "orbit-000.png" +
                             " ]; do sleep 0.02; done; kill -INT $pid; wait $pid; echo status=$?";
  const test::CommandResult r = test::runCommand("sh -c '" + script + "'");
  EXPECT_NE(r.out.find("status=130"), std::string::npos) << r.out << r.err;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(folder.path())) frames += e.path().filename().string().rfind("orbit-", 0) == 0;
  EXPECT_NE(r.err.find("kept the " + std::to_string(frames) + " of 3600 frames"), std::string::npos) << r.err;
  EXPECT_GE(frames, 1u);
}

TEST(CliCancel, Bench_accuracy_stops_on_SIGTERM_with_exit_130) {
  // Runs about 3.5 min to the end; the signal arrives while it loads or renders.
  const test::CommandResult r = test::runCommand("sh -c 'timeout -s KILL 60 " + kTumorvis +
                                                 " bench accuracy --models phong & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo status=$?'");
  EXPECT_NE(r.out.find("status=130"), std::string::npos) << r.out << r.err;
}

TEST(CliInfo, Info_json_on_Latin_1_text_converts_it_to_UTF_8_with_exit_0) {
  test::TempFolder folder;
  DicomWriteOptions options;
  options.extraAttributes = [](DcmItem& ds, int) {
    ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
    ds.putAndInsertString(DCM_SeriesDescription, "T1 \xE9t\xE9"); // "T1 été" in Latin-1
  };
  writeDicomSeries(ImageF(test::makeGeometry(4, 4, 2), 1.f), folder / "series", options);
  const test::CommandResult r = runBounded("info " + folder / "series --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["series"][0]["description"], "T1 \xC3\xA9t\xC3\xA9");
}

TEST(CliMessages, A_file_name_with_a_newline_stays_one_escaped_line) {
  test::TempFolder folder;
  const std::string name = folder.path() + "/two\nlines.nii";
  std::ofstream(name) << "not a NIfTI file";
  const test::CommandResult r = test::runCommand("timeout -s KILL 60 " + kTumorvis + " info '" + name + "'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("two\\nlines.nii"), std::string::npos) << r.err;
}
