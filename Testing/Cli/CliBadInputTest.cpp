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
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST(CliCancel, Ctrl_C_while_the_PNG_is_written_leaves_the_old_file_after_saying_none_was_written) {
  // Issue 14, defect 8: a SIGINT while the final PNG was written said "no output written" and
  // left the file. The commit waits 3 s (TUMORVIS_TEST_COMMIT_DELAY_MS: a slow disk) with the
  // temporary complete; the signal is sent once the temporary exists (an event, not a delay).
  test::TempFolder folder;
  writeBall(folder / "ball.nii.gz");
  std::ofstream(folder / "out.png") << "the old picture\n";
  const std::string script = "TUMORVIS_TEST_COMMIT_DELAY_MS=3000 timeout -s KILL 60 " + kTumorvis + " render --volume " +
                             folder / "ball.nii.gz --size 64x64 -o " + folder / "out.png & pid=$!; n=0; until ls " +
                             folder.path() + "/.out.partial-* >/dev/null 2>&1 || [ $n -ge 2000 ]; do sleep 0.02; n=$((n+1)); done; " +
                             "kill -INT $pid; wait $pid; echo status=$?";
  const test::CommandResult r = test::runCommand("sh -c '" + script + "'");
  EXPECT_NE(r.out.find("status=130"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("no output written"), std::string::npos) << r.err;
  EXPECT_EQ(test::readText(folder / "out.png"), "the old picture\n"); // not replaced
  for (const auto& e : fs::directory_iterator(folder.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path(); // no temporary left
}

TEST(CliCancel, Bench_accuracy_stops_on_SIGTERM_with_exit_130) {
  // The signal is sent as soon as the process catches SIGTERM (SigCgt in /proc, bit 15), so it
  // arrives while the bench loads or renders (a few seconds of work), not before the handler
  // exists however slow the start (the dispatcher execs the full executable).
  const std::string wait = R"(i=0; while [ $i -lt 600 ]; do m=$(awk '/^SigCgt/ {print $2}' /proc/$pid/status 2>/dev/null); )"
                           R"([ -n "$m" ] && [ $(( 0x$m & 0x4000 )) -ne 0 ] && break; sleep 0.05; i=$((i+1)); done; )";
  // No `timeout` in front: it would catch the signal itself; a watchdog kills a hung bench.
  const test::CommandResult r = test::runCommand("{ " + kTumorvis + " bench accuracy --models phong,shadow-volume & pid=$!; "
                                                 "(sleep 60; kill -KILL $pid) >/dev/null 2>&1 & dog=$!; " + wait +
                                                 "kill -TERM $pid; wait $pid; echo status=$?; kill $dog; }");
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

TEST(CliMessages, The_NIfTI_library_prints_none_of_its_own_lines_on_broken_files) {
  // Issue 14, defect 10: niftilib's "** ERROR ..." lines reached the terminal next to ours.
  // Each file breaks a different stage: our header check, zlib inside niftilib, niftilib's
  // extension reader.
  test::TempFolder folder;
  writeBall(folder / "ball.nii");
  writeBall(folder / "ball.nii.gz");
  const std::string plain = test::readText(folder / "ball.nii"), packed = test::readText(folder / "ball.nii.gz");
  std::string magic = plain, extension = plain, crc = packed;
  magic.replace(344, 4, std::string("n+2\0", 4));
  extension[348] = 1;                               // "an extension follows" ...
  extension.replace(352, 8, "\x10\x00\x00\x00\x07\x00\x00\x00"); // ... of 16 bytes, code 7: the voxels
  crc[crc.size() - 6] = char(crc[crc.size() - 6] ^ 0x5a); // gzip trailer: CRC-32 of the data
  const std::pair<std::string, std::string> files[] = {
      {"magic.nii", magic},
      {"extension.nii", extension},
      {"crc.nii.gz", crc},
      {"cut.nii.gz", packed.substr(0, packed.size() * 6 / 10)},
      {"header-only.nii", plain.substr(0, 352)},
  };
  for (const auto& [name, bytes] : files) {
    SCOPED_TRACE(name);
    test::writeText(folder / name, bytes);
    for (const char* command : {"info ", "stats "}) {
      const test::CommandResult r = runBounded(command + folder / name);
      if (r.status == 0) continue; // niftilib may accept what the change left valid; then nothing is printed on stderr
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
      EXPECT_EQ(r.err.find("** "), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("nifti_"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    }
  }
}

TEST(CliMessages, A_read_only_output_folder_says_permission_denied_in_one_line) {
  // Issue 14, defect 10: two niftilib lines and "No such file or directory". Root may write
  // anywhere, so as root the command runs as nobody (setpriv).
  test::TempFolder folder;
  writeBall(folder / "ball.nii.gz");
  fs::create_directory(folder / "locked");
  fs::permissions(folder / "locked", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                         fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(folder.path(), fs::perms::others_exec | fs::perms::others_read, fs::perm_options::add);
  fs::permissions(folder / "ball.nii.gz", fs::perms::others_read, fs::perm_options::add);
  const std::string asUser = geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  for (const std::string output : {"out.nii.gz", "out.nii"}) {
    SCOPED_TRACE(output);
    const test::CommandResult r = test::runCommand(asUser + "timeout -s KILL 60 " + kTumorvis + " convert " + folder / "ball.nii.gz -o " +
                                                   folder / ("locked/" + output));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("permission denied"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("locked/" + output), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("No such file"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("** "), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(folder / "locked"));
}

namespace {

/// Runs `command` (sh -c, output discarded) and returns its exit status and peak resident
/// memory in KiB, the shell's and its children's (wait4's rusage).
std::pair<int, long> statusAndPeakKb(const std::string& command) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", (command + " >/dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

} // namespace

TEST(CliInfo, A_file_cut_inside_a_header_element_claiming_872_MB_is_skipped_without_allocating_it) {
  // Found by tv_fuzz_rtstruct (regressions/rtstruct/timeout-f86f7e...): a DICOM file whose
  // SOPClassUID claims 0x3400001E bytes, cut off after 40. DCMTK keeps the element; reading it
  // to ask "is this a segmentation?" allocated the 872 MB first. A release build's malloc
  // hands that out untouched, so the peak bites under the sanitizers (scripts/test.sh), whose
  // allocator clears it; CorruptDicom checks the element is never loaded.
  test::TempFolder folder;
  std::string bytes("\x08\x00\x05\x00\x0a\x00\x00\x00ISO_IR 100", 18);            // (0008,0005), implicit VR
  bytes += std::string("\x08\x00\x16\x00\x1e\x00\x00\x34", 8) + std::string(40, '4'); // (0008,0016), 872,415,262 bytes
  test::writeText(folder / "cut.dcm", bytes);
  const auto [status, peakKb] = statusAndPeakKb("timeout -s KILL 60 " + kTumorvis + " info " + folder / "cut.dcm");
  EXPECT_EQ(status, 2);
  EXPECT_LT(peakKb, 400L * 1024) << "the claimed length was allocated";
  const test::CommandResult r = runBounded("info " + folder / "cut.dcm");
  EXPECT_EQ(test::lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("cut.dcm"), std::string::npos) << r.err;
}
