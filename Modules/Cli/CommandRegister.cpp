// tumorvis register: rigid registration. `tumorvis register --help` lists the options (declared below).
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

struct RegisterOptions {
  std::string fixed, moving, output;
  std::optional<std::string> resampled;
  unsigned samples = RigidRegistrationSettings{}.samplesPerLevel;
  bool json = false;
};

void declare(CLI::App& command, RegisterOptions& o) {
  addText(command, "--fixed", "F", o.fixed, "the fixed image: a NIfTI file or a DICOM series folder")->required();
  addText(command, "--moving", "M", o.moving, "the moving image: a NIfTI file or a DICOM series folder")->required();
  addText(command, "-o", "T.tfm", o.output, "the transform (.tfm, .txt, .h5, .hdf5); it maps fixed points to moving points")
      ->required();
  addText(command, "--resampled", "OUT.nii.gz", o.resampled, "also the moving image resampled on the fixed grid");
  addInteger(command, "--samples", "N", o.samples, 100, 100000000, "metric samples per pyramid level");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int run(const RegisterOptions& o) {
  const auto& resampledPath = o.resampled;
  // Every output is checked before the 15 s of registration, not after.
  if (!isTransformPath(o.output)) throw InputError(o.output, "transform file must end in .tfm, .txt, .h5 or .hdf5");
  checkOutputFile(o.output);
  if (resampledPath) {
    if (!isNiftiPath(*resampledPath)) throw InputError(*resampledPath, "output must end in .nii or .nii.gz");
    checkOutputFile(*resampledPath);
  }
  RigidRegistrationSettings settings;
  settings.samplesPerLevel = o.samples;
  TerminalProgress progress;
  const ImageF fixed = loadOneVolume(o.fixed, progress);
  const ImageF moving = loadOneVolume(o.moving, progress);
  const RigidRegistrationResult r = registerRigid(fixed, moving, settings, progress);
  // Both outputs are written to temporaries and renamed together at the end: a failed
  // --resampled leaves the old transform in place.
  PendingFile transform(o.output);
  writeItkTransform(r.fixedToMoving, transform.temporaryPath());
  std::optional<PendingFile> resampled;
  if (resampledPath) {
    resampled.emplace(*resampledPath);
    writeNifti(resampleLinear(moving, fixed.geometry, r.fixedToMoving, 0.0f, progress), resampled->temporaryPath(), {}, progress);
  }
  progress.step(1.0, "writing");
  transform.commit();
  if (resampled) resampled->commit();
  if (o.json) {
    nlohmann::json j = {{"transform_file", o.output}, {"metric", r.metricValue}, {"iterations", r.iterations},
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
                o.output.c_str());
  }
  return 0;
}

} // namespace

void addRegisterCommand(CommandTable& table) {
  table.add(table.top(), "register",
            "rigid (6 DOF) Mattes mutual-information registration (ITK v4, 3-level pyramid, centred initialisation)", declare,
            run);
}

} // namespace tv::cli
