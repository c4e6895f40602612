// tumorvis bench registration --study DIR [--elastix] [--json]
//   every series of a sample study registered to the baseline T1; TRE against truth.json
//   over brain voxels (brain-extracted Colin27), time; with --elastix the same pairs with
//   elastix (standard rigid Mattes-MI parameter file), side by side.
#include "Arguments.h"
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

#include "Rendering/Illumination/Models.h"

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

} // namespace

namespace {

int runAccuracy(int argc, char** argv) {
  Arguments args(argc, argv, 3, {"--csv", "--plot", "--volume", "--size", "--models"}, {"--json", "--truth"});
  if (auto csv = args.value("--csv")) checkOutputFile(*csv);
  if (auto plot = args.value("--plot")) checkOutputFile(*plot);
  bench::AccuracySettings settings;
  const bool truth = args.flag("--truth"); // against the brute-force reference (a small view: 96 by default)
  settings.width = settings.height = int(args.integer("--size", truth ? 96 : settings.width, 16, 4096));
  if (auto models = args.value("--models")) {
    std::istringstream list(*models);
    for (std::string name; std::getline(list, name, ',');) {
      if (!modelByName(name) || name == "auto") throw InputError(name, "unknown model for the bench (" + modelNames() + ")");
      settings.models.push_back(name);
    }
  }
  TerminalProgress progress;
  const ImageF volume = args.value("--volume") ? loadVolume(describeVolumes(*args.value("--volume"), progress), "", progress)
                                               : readNiftiFloat(TUMORVIS_CH2_PATH);
  bench::TruthReferences references(bench::TruthSettings{}, progress);
  if (truth) settings.againstTruth = references.hook();
  const auto rows = bench::runAccuracyBench(volume, settings, progress);
  const auto sceneRows = truth ? bench::runTruthScenes(settings, references, progress) : std::vector<bench::TruthSceneRow>{};
  if (auto csv = args.value("--csv")) {
    PendingFile pending(*csv);
    {
      std::ofstream out(pending.temporaryPath());
      out << bench::accuracyCsv(rows);
      if (!out) throw InputError(*csv, "cannot write");
    }
    pending.commit();
  }
  if (auto plot = args.value("--plot")) {
    const std::string name = args.value("--volume") ? fs::path(*args.value("--volume")).filename().string() : "Colin27 (ch2)";
    writePng(bench::accuracyPlot(rows, {name, settings.width, settings.height, RayCastSettings{}.stepMm}), *plot);
  }
  if (args.flag("--json")) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
      j.push_back({{"model", r.model}, {"knob", r.knob}, {"value", r.value}, {"time_ms", r.timeMs}, {"build_ms", r.buildMs},
                   {"memory_mb", r.memoryMb}, {"rmse", r.rmse}, {"psnr", r.psnr},
                   {"truth_rmse", std::isfinite(r.truthRmse) ? nlohmann::json(r.truthRmse) : nlohmann::json()}});
    nlohmann::json out{{"rows", j}};
    if (truth) {
      out["scenes"] = nlohmann::json::array();
      for (const auto& r : sceneRows) out["scenes"].push_back({{"scene", r.scene}, {"model", r.model}, {"truth_rmse", r.rmse}, {"reference_noise_rmse", r.noiseRmse}});
      out["references"] = nlohmann::json::array();
      for (const auto& r : references.references())
        out["references"].push_back({{"model", r.model}, {"noise_rmse", r.noiseRmse}, {"seconds", r.seconds}});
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

} // namespace

int runBench(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "accuracy") return runAccuracy(argc, argv);
  if (argc < 3 || std::string(argv[2]) != "registration") throw UsageError{"bench takes: accuracy, registration"};
  // registration
  Arguments args(argc, argv, 3, {"--study", "--brain", "--samples", "--bins", "--sigmas", "--shrink", "--only", "--match"}, {"--json", "--elastix", "--bspline", "--via-own-t1"});
  const auto study = args.value("--study");
  if (!study) throw UsageError{"bench registration needs --study DIR (a sample study)"};
  RigidRegistrationSettings settings;
  settings.samplesPerLevel = unsigned(args.integer("--samples", long(settings.samplesPerLevel), 100, 100000000));
  settings.fixedResolutionMatchingMm = args.number("--match", settings.fixedResolutionMatchingMm, 0, 100);
  settings.bsplineMovingInterpolation = args.flag("--bspline");
  settings.histogramBins = unsigned(args.integer("--bins", long(settings.histogramBins), 4, 1024));
  if (auto sigmas = args.value("--sigmas")) settings.smoothingSigmasMm = parseNumberList(*sigmas, "--sigmas", 0, 100);
  if (auto shrink = args.value("--shrink")) {
    settings.shrinkFactors.clear();
    for (double f : parseNumberList(*shrink, "--shrink", 1, 64)) {
      if (f != std::floor(f)) throw UsageError{"--shrink takes whole factors in 1..64, not '" + *shrink + "'"};
      settings.shrinkFactors.push_back(unsigned(f));
    }
  }
  TerminalProgress progress;
  const auto cases = bench::registrationCases(*study);
  const StudyManifest manifest = readStudyManifest(*study);
  const ImageF reference = loadVolume(describeVolumes(manifest.timePoints[0].series[SeriesT1].folder), "");
  const auto brain = bench::brainPoints(args.value("--brain").value_or(TUMORVIS_CH2BET_PATH));
  const std::string only = args.value("--only").value_or("");
  std::vector<bench::RegistrationCase> selected;
  for (const auto& c : cases)
    if (only.empty() || only == c.timePoint + "/" + c.series) selected.push_back(c);

  std::vector<bench::RegistrationRow> rows;
  const auto match = args.value("--match");
  for (const auto& c : selected) {
    RigidRegistrationSettings caseSettings = settings;
    // PET as the study index registers it, unless --match says otherwise.
    if (c.series == "PET" && !match) caseSettings.fixedResolutionMatchingMm = StudyTumorIndexOptions{}.petResolutionMatchingMm;
    rows.push_back(bench::runTumorvisCase(c, reference, brain, caseSettings, progress));
  }
  if (args.flag("--via-own-t1")) {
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
  if (args.flag("--elastix")) {
    char pattern[] = "/tmp/tumorvis-elastix-XXXXXX";
    const fs::path work = mkdtemp(pattern);
    std::ofstream(work / "rigid.txt") << kElastixRigidParameters;
    const std::string referenceNifti = (work / "reference.nii").string();
    writeNifti(reference, referenceNifti);
    for (const auto& c : selected) rows.push_back(runElastix(c, referenceNifti, brain, work));
    fs::remove_all(work);
  }
  if (args.flag("--json")) {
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

} // namespace tv::cli
