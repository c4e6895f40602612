// tumorvis register --fixed F --moving M -o T.tfm [--resampled OUT.nii.gz] [--json]
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "Core/Resampling.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"
#include "Registration/RigidRegistration.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

namespace tv::cli {

ImageF loadOneVolume(const std::string& path, ProgressReporter& progress) {
  return loadVolume(describeVolumes(path, progress), "", progress);
}

namespace {

bool isTransformPath(const std::string& path) {
  for (const char* suffix : {".tfm", ".txt", ".h5", ".hdf5"})
    if (path.size() > std::strlen(suffix) && path.compare(path.size() - std::strlen(suffix), std::strlen(suffix), suffix) == 0) return true;
  return false;
}

} // namespace

int runRegister(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--fixed", "--moving", "-o", "--resampled", "--samples"}, {"--json"});
  const auto fixedPath = args.value("--fixed"), movingPath = args.value("--moving"), output = args.value("-o");
  if (!fixedPath || !movingPath || !output) throw UsageError{"register needs --fixed F --moving M -o T.tfm"};
  const auto resampledPath = args.value("--resampled");
  // Every output is checked before the 15 s of registration, not after.
  if (!isTransformPath(*output)) throw InputError(*output, "transform file must end in .tfm, .txt, .h5 or .hdf5");
  checkOutputFile(*output);
  if (resampledPath) {
    if (!isNiftiPath(*resampledPath)) throw InputError(*resampledPath, "output must end in .nii or .nii.gz");
    checkOutputFile(*resampledPath);
  }
  RigidRegistrationSettings settings;
  settings.samplesPerLevel = unsigned(args.integer("--samples", long(settings.samplesPerLevel), 100, 100000000));
  TerminalProgress progress;
  const ImageF fixed = loadOneVolume(*fixedPath, progress);
  const ImageF moving = loadOneVolume(*movingPath, progress);
  const RigidRegistrationResult r = registerRigid(fixed, moving, settings, progress);
  // Both outputs are written to temporaries and renamed together at the end: a failed
  // --resampled leaves the old transform in place.
  PendingFile transform(*output);
  writeItkTransform(r.fixedToMoving, transform.temporaryPath());
  std::optional<PendingFile> resampled;
  if (resampledPath) {
    resampled.emplace(*resampledPath);
    writeNifti(resampleLinear(moving, fixed.geometry, r.fixedToMoving, 0.0f, progress), resampled->temporaryPath(), {}, progress);
  }
  progress.step(1.0, "writing");
  transform.commit();
  if (resampled) resampled->commit();
  if (args.flag("--json")) {
    nlohmann::json j = {{"transform_file", *output}, {"metric", r.metricValue}, {"iterations", r.iterations},
                        {"seconds", r.seconds}, {"levels", r.log}};
    nlohmann::json m = nlohmann::json::array();
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c) m.push_back(r.fixedToMoving.rotation[c][row]);
    j["matrix"] = m;
    j["translation"] = {r.fixedToMoving.translation.x, r.fixedToMoving.translation.y, r.fixedToMoving.translation.z};
    std::cout << j.dump(2) << std::endl;
  } else {
    for (const auto& line : r.log) std::printf("%s\n", line.c_str());
    std::printf("metric %.6f, %u iterations, %.2f s; transform written to %s\n", r.metricValue, r.iterations, r.seconds,
                output->c_str());
  }
  return 0;
}

} // namespace tv::cli
