// tumorvis bench accuracy | registration: `tumorvis bench accuracy --help` and `tumorvis bench
// registration --help` list the options (declared below).
//   registration: every series of a sample study registered to the baseline T1; TRE against
//   truth.json over brain voxels (brain-extracted Colin27), time; with --elastix the same pairs
//   with elastix (standard rigid Mattes-MI parameter file), side by side.
#include "Commands.h"
#include "TerminalProgress.h"

#include "Bench/AccuracyBench.h"
#include "Bench/AccuracyPlot.h"
#include "Bench/AccuracyTruth.h"
#include "Bench/RegistrationBench.h"
#include "Core/PendingFile.h"
#include "IO/PngIO.h"
#include "Core/Error.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Tumor/StudyTumorIndex.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>

namespace fs = std::filesystem;

namespace tv::cli {

namespace {

const char* kElastixRigidParameters = R"((FixedInternalImagePixelType "float")
(MovingInternalImagePixelType "float")
(Registration "MultiResolutionRegistration")
(Interpolator "BSplineInterpolator")
(ResampleInterpolator "FinalBSplineInterpolator")
(Resampler "DefaultResampler")
(FixedImagePyramid "FixedSmoothingImagePyramid")
(MovingImagePyramid "MovingSmoothingImagePyramid")
(Optimizer "AdaptiveStochasticGradientDescent")
(Transform "EulerTransform")
(Metric "AdvancedMattesMutualInformation")
(AutomaticScalesEstimation "true")
(AutomaticTransformInitialization "true")
(AutomaticTransformInitializationMethod "GeometricalCenter")
(HowToCombineTransforms "Compose")
(NumberOfHistogramBins 32)
(NumberOfResolutions 4)
(MaximumNumberOfIterations 250)
(NumberOfSpatialSamples 2048)
(NewSamplesEveryIteration "true")
(ImageSampler "RandomCoordinate")
(BSplineInterpolationOrder 1)
(FinalBSplineInterpolationOrder 3)
(DefaultPixelValue 0)
(WriteResultImage "false")
(ResultImagePixelType "float")
(ResultImageFormat "nii")
)";

bench::RegistrationRow runElastix(const bench::RegistrationCase& c, const std::string& referenceNifti,
                                  const std::vector<glm::dvec3>& brain, const fs::path& work) {
  const fs::path moving = work / (c.timePoint + "_" + c.series + ".nii");
  writeNifti(loadVolume(describeVolumes(c.movingFolder), ""), moving.string());
  const fs::path out = work / (c.timePoint + "_" + c.series + "_elastix");
  fs::create_directories(out);
  const std::string command = "elastix -f " + referenceNifti + " -m " + moving.string() + " -p " +
                              (work / "rigid.txt").string() + " -out " + out.string() + " -threads 2 >/dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0) throw InputError("elastix", "failed on " + moving.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RigidTransform t = bench::readElastixEulerTransform((out / "TransformParameters.0.txt").string());
  const TargetRegistrationError tre = targetRegistrationError(t, c.truth, brain);
  return {"elastix", c.timePoint, c.series, tre.mean, tre.max, seconds, 0};
}

struct AccuracyOptions {
  bench::AccuracySettings settings; ///< --size sets width, and height to the same
  std::optional<int> size; ///< default: the settings' width, 96 with --truth
  std::optional<std::string> volume, csv, plot;
  bool json = false, truth = false;
};

void declareAccuracy(CLI::App& command, AccuracyOptions& o) {
  addText(command, "--volume", "V", o.volume, "a NIfTI file or DICOM series (default: Debian's Colin27 T1)");
  addInteger(command, "--size", "N", o.size, 16, 4096, "image side in pixels (default 128, 96 with --truth)");
  addChoiceList(command, "--models", "M1,M2...", o.settings.models, illuminationModelNames(false), // auto is not one model
                "only these models (default: every one)");
  addText(command, "--csv", "F", o.csv, "the rows as CSV");
  addText(command, "--plot", "F.png", o.plot, "a log-log plot of error against time (colour = model, marker = knob)");
  addFlag(command, "--truth", o.truth, "also the RMSE against the brute-force reference (Rendering/Reference), and the analytic scenes");
  addFlag(command, "--json", o.json, "the rows as JSON on stdout");
}

int runAccuracy(const AccuracyOptions& o) {
  if (auto csv = o.csv) checkOutputFile(*csv);
  if (auto plot = o.plot) checkOutputFile(*plot);
  bench::AccuracySettings settings = o.settings;
  // Against the brute-force reference the view is small (96 by default): the reference is slow on purpose.
  settings.width = settings.height = o.size.value_or(o.truth ? 96 : settings.width);
  TerminalProgress progress;
  const ImageF volume = o.volume ? loadVolume(describeVolumes(*o.volume, progress), "", progress)
                                 : readNiftiFloat(TUMORVIS_CH2_PATH);
  bench::TruthReferences references(bench::TruthSettings{}, progress);
  if (o.truth) settings.againstTruth = references.hook();
  const auto rows = bench::runAccuracyBench(volume, settings, progress);
  const auto sceneRows = o.truth ? bench::runTruthScenes(settings, references, progress) : std::vector<bench::TruthSceneRow>{};
  if (auto csv = o.csv) {
    PendingFile pending(*csv);
    {
      std::ofstream out(pending.temporaryPath());
      out << bench::accuracyCsv(rows);
      if (!out) throw InputError(*csv, "cannot write");
    }
    pending.commit();
  }
  if (auto plot = o.plot) {
    const std::string name = o.volume ? fs::path(*o.volume).filename().string() : "Colin27 (ch2)";
    writePng(bench::accuracyPlot(rows, {name, settings.width, settings.height, RayCastSettings{}.stepMm}), *plot);
  }
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"model", r.model}, {"knob", r.knob}, {"value", r.value}, {"time_ms", r.timeMs}, {"build_ms", r.buildMs},
                   {"memory_mb", r.memoryMb}, {"rmse", r.rmse}, {"psnr", r.psnr},
                   {"truth_rmse", std::isfinite(r.truthRmse) ? nlohmann::json(r.truthRmse) : nlohmann::json()}});
    nlohmann::json out{{"rows", j}};
    if (o.truth) {
      out["scenes"] = nlohmann::json::array();
      for (const auto& r : sceneRows) out["scenes"].push_back({{"scene", r.scene}, {"model", r.model}, {"truth_rmse", r.rmse}, {"reference_noise_rmse", r.noiseRmse}});
      out["references"] = nlohmann::json::array();
      for (const auto& r : references.references())
        out["references"].push_back({{"model", r.model}, {"noise_rmse", r.noiseRmse}, {"directions", r.directions}, {"seconds", r.seconds}});
    }
    std::cout << out.dump(2) << std::endl;
  } else {
    std::printf("%-26s %-19s %8s %10s %10s %9s %10s %8s %10s\n", "model", "knob", "value", "time ms", "build ms", "memory MB", "rmse",
                "psnr", "truth rmse");
    for (const auto& r : rows)
      std::printf("%-26s %-19s %8g %10.1f %10.1f %9.1f %10.2e %8.2f %10.2e\n", r.model.c_str(), r.knob.c_str(), r.value, r.timeMs,
                  r.buildMs, r.memoryMb, r.rmse, r.psnr, r.truthRmse);
    for (const auto& r : sceneRows)
      std::printf("scene %-14s %-26s truth rmse %10.2e (reference noise %8.1e)\n", r.scene.c_str(), r.model.c_str(), r.rmse, r.noiseRmse);
  }
  return 0;
}

struct RegistrationOptions {
  std::string study;
  std::string brain = TUMORVIS_CH2BET_PATH;
  RigidRegistrationSettings settings;
  std::optional<double> match; ///< given: also for PET, instead of the study index's matching
  std::string only;
  bool json = false, elastix = false, viaOwnT1 = false;
};

std::string joinedNumbers(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + shortDefault(v);
  return text;
}

void declareRegistration(CLI::App& command, RegistrationOptions& o) {
  RigidRegistrationSettings& s = o.settings;
  addText(command, "--study", "DIR", o.study, "a sample study (its truth.json)")->required();
  addText(command, "--brain", "MASK", o.brain, "the brain voxels the TRE is measured over");
  addFlag(command, "--elastix", o.elastix, "also elastix (standard rigid Mattes-MI parameter file) on the same pairs");
  addInteger(command, "--samples", "N", s.samplesPerLevel, 100, 100000000, "metric samples per pyramid level");
  addInteger(command, "--bins", "N", s.histogramBins, 4, 1024, "Mattes histogram bins");
  addParsed(
      command, "--sigmas", "MM,MM...", s.smoothingSigmasMm,
      [](const std::string& text) { return parseNumberList(text, "--sigmas", 0, 100); },
      "smoothing sigma per pyramid level in mm (each in 0..100)")
      ->default_str(joinedNumbers(s.smoothingSigmasMm));
  addParsed(
      command, "--shrink", "F,F...", s.shrinkFactors,
      [](const std::string& text) {
        std::vector<unsigned> factors;
        for (double f : parseNumberList(text, "--shrink", 1, 64)) {
          if (f != std::floor(f)) throw UsageError{"--shrink takes whole factors in 1..64, not '" + text + "'"};
          factors.push_back(unsigned(f));
        }
        return factors;
      },
      "shrink factor per pyramid level (whole numbers in 1..64)")
      ->default_str(joinedNumbers(std::vector<double>(s.shrinkFactors.begin(), s.shrinkFactors.end())));
  addNumber(command, "--match", "MM", o.match, 0, 100,
            "blur the fixed image by this sigma for every series (default: 0, and the study index's for PET)");
  addFlag(command, "--bspline", s.bsplineMovingInterpolation, "cubic B-spline interpolation of the moving image");
  addText(command, "--only", "TP/SERIES", o.only, "only this case, e.g. tp2/PET");
  addFlag(command, "--via-own-t1", o.viaOwnT1, "also follow-up T2 and PET through the follow-up T1");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runRegistration(const RegistrationOptions& o) {
  const std::string& study = o.study;
  RigidRegistrationSettings settings = o.settings;
  if (o.match) settings.fixedResolutionMatchingMm = *o.match;
  TerminalProgress progress;
  const auto cases = bench::registrationCases(study);
  const StudyManifest manifest = readStudyManifest(study);
  const ImageF reference = loadVolume(describeVolumes(manifest.timePoints[0].series[SeriesT1].folder), "");
  const auto brain = bench::brainPoints(o.brain);
  const std::string& only = o.only;
  std::vector<bench::RegistrationCase> selected;
  for (const auto& c : cases)
    if (only.empty() || only == c.timePoint + "/" + c.series) selected.push_back(c);

  std::vector<bench::RegistrationRow> rows;
  const auto& match = o.match;
  for (const auto& c : selected) {
    RigidRegistrationSettings caseSettings = settings;
    // PET as the study index registers it, unless --match says otherwise.
    if (c.series == "PET" && !match) caseSettings.fixedResolutionMatchingMm = StudyTumorIndexOptions{}.petResolutionMatchingMm;
    rows.push_back(bench::runTumorvisCase(c, reference, brain, caseSettings, progress));
  }
  if (o.viaOwnT1) {
    // Follow-up T2 and PET through the follow-up T1, whose registration is measured above.
    const ImageF ownT1 = loadVolume(describeVolumes(manifest.timePoints[1].series[SeriesT1].folder), "");
    const RigidTransform referenceToOwnT1 = registerRigid(reference, ownT1, settings, progress).fixedToMoving;
    for (const auto& c : selected) {
      if (c.timePoint != manifest.timePoints[1].name || c.series == "T1") continue;
      RigidRegistrationSettings caseSettings = settings;
      if (c.series == "PET" && !match) caseSettings.fixedResolutionMatchingMm = StudyTumorIndexOptions{}.petResolutionMatchingMm;
      rows.push_back(bench::runTumorvisCaseViaOwnT1(c, ownT1, referenceToOwnT1, brain, caseSettings, progress));
    }
  }
  if (o.elastix) {
    char pattern[] = "/tmp/tumorvis-elastix-XXXXXX";
    const fs::path work = mkdtemp(pattern);
    std::ofstream(work / "rigid.txt") << kElastixRigidParameters;
    const std::string referenceNifti = (work / "reference.nii").string();
    writeNifti(reference, referenceNifti);
    for (const auto& c : selected) rows.push_back(runElastix(c, referenceNifti, brain, work));
    fs::remove_all(work);
  }
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"method", r.method}, {"timepoint", r.timePoint}, {"series", r.series}, {"tre_mean_mm", r.treMeanMm},
                   {"tre_max_mm", r.treMaxMm}, {"seconds", r.seconds}, {"iterations", r.iterations}});
    std::cout << nlohmann::json{{"brain_points", brain.size()}, {"rows", j}}.dump(2) << std::endl;
  } else {
    std::printf("%-9s %-4s %-4s %12s %12s %9s\n", "method", "tp", "ser", "TRE mean mm", "TRE max mm", "time s");
    for (const auto& r : rows)
      std::printf("%-9s %-4s %-4s %12.4f %12.4f %9.2f\n", r.method.c_str(), r.timePoint.c_str(), r.series.c_str(),
                  r.treMeanMm, r.treMaxMm, r.seconds);
  }
  return 0;
}

} // namespace

void addBenchCommands(CommandTable& table) {
  CLI::App& bench = table.group(table.top(), "bench", "accuracy-vs-time and registration benchmarks");
  table.add(bench, "accuracy",
            "every model's quality knobs swept one at a time from a converged reference: time, build time, memory, RMSE, PSNR",
            declareAccuracy, runAccuracy);
  table.add(bench, "registration", "every series of a sample study registered to the baseline T1: TRE against truth.json, time",
            declareRegistration, runRegistration);
}

} // namespace tv::cli
