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
#include <iostream>

namespace tv::cli {

ImageF loadOneVolume(const std::string& path, ProgressReporter& progress) {
  return loadVolume(describeVolumes(path, progress), "", progress);
}

int runRegister(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--fixed", "--moving", "-o", "--resampled", "--samples"}, {"--json"});
  const auto fixedPath = args.value("--fixed"), movingPath = args.value("--moving"), output = args.value("-o");
  if (!fixedPath || !movingPath || !output) throw UsageError{"register needs --fixed F --moving M -o T.tfm"};
  checkOutputFile(*output);
  if (auto resampled = args.value("--resampled")) checkOutputFile(*resampled);
  TerminalProgress progress;
  const ImageF fixed = loadOneVolume(*fixedPath, progress);
  const ImageF moving = loadOneVolume(*movingPath, progress);
  RigidRegistrationSettings settings;
  if (auto samples = args.value("--samples")) settings.samplesPerLevel = unsigned(std::stoul(*samples));
  const RigidRegistrationResult r = registerRigid(fixed, moving, settings, progress);
  writeItkTransform(r.fixedToMoving, *output);
  if (auto resampled = args.value("--resampled")) writeNifti(resampleLinear(moving, fixed.geometry, r.fixedToMoving), *resampled);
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
