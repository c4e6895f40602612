#include "Bench/RegistrationBench.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace tv::bench {

std::vector<RegistrationCase> registrationCases(const std::string& studyFolder) {
  const StudyManifest study = readStudyManifest(studyFolder);
  const fs::path truthFile = fs::path(study.root) / "truth.json";
  std::ifstream in(truthFile);
  if (!in) throw InputError(truthFile.string(), "no truth.json: not a sample study");
  nlohmann::json truth;
  in >> truth;
  std::vector<RegistrationCase> cases;
  for (std::size_t t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      if (t == 0 && k == SeriesT1) continue; // the reference itself
      if (!study.timePoints[t].series[std::size_t(k)].present()) continue;
      const auto& j = truth["timepoints"][t]["transforms"][seriesKindName(k)]["from_reference"];
      RegistrationCase c;
      c.timePoint = study.timePoints[t].name;
      c.series = seriesKindName(k);
      for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) c.truth.rotation[col][r] = j["matrix"][std::size_t(r * 3 + col)].get<double>();
        c.truth.translation[r] = j["translation"][std::size_t(r)].get<double>();
      }
      c.movingFolder = study.timePoints[t].series[std::size_t(k)].folder;
      cases.push_back(c);
    }
  return cases;
}

std::vector<glm::dvec3> brainPoints(const std::string& brainMaskPath, int stride) {
  const ImageF brain = readNiftiFloat(brainMaskPath);
  std::vector<glm::dvec3> points;
  const Geometry& g = brain.geometry;
  for (std::size_t k = 0; k < g.size[2]; k += std::size_t(stride))
    for (std::size_t j = 0; j < g.size[1]; j += std::size_t(stride))
      for (std::size_t i = 0; i < g.size[0]; i += std::size_t(stride))
        if (brain.at(i, j, k) > 0) points.push_back(g.indexToWorld(glm::dvec3(i, j, k)));
  return points;
}

RegistrationRow runTumorvisCase(const RegistrationCase& c, const ImageF& reference, const std::vector<glm::dvec3>& brain,
                                const RigidRegistrationSettings& settings, ProgressReporter& progress) {
  const ImageF moving = loadVolume(describeVolumes(c.movingFolder), "");
  const RigidRegistrationResult r = registerRigid(reference, moving, settings, progress);
  const TargetRegistrationError tre = targetRegistrationError(r.fixedToMoving, c.truth, brain);
  return {"tumorvis", c.timePoint, c.series, tre.mean, tre.max, r.seconds, r.iterations};
}

RegistrationRow runTumorvisCaseViaOwnT1(const RegistrationCase& c, const ImageF& ownT1, const RigidTransform& referenceToOwnT1,
                                        const std::vector<glm::dvec3>& brain, const RigidRegistrationSettings& settings,
                                        ProgressReporter& progress) {
  const ImageF moving = loadVolume(describeVolumes(c.movingFolder), "");
  const RigidRegistrationResult r = registerRigid(ownT1, moving, settings, progress);
  const TargetRegistrationError tre = targetRegistrationError(referenceToOwnT1.then(r.fixedToMoving), c.truth, brain);
  return {"tumorvis-via-own-t1", c.timePoint, c.series, tre.mean, tre.max, r.seconds, r.iterations};
}

RigidTransform readElastixEulerTransform(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read elastix transform parameters");
  std::vector<double> parameters, center;
  std::string line;
  auto numbers = [](const std::string& l) {
    std::vector<double> v;
    std::istringstream s(l.substr(l.find(' ') + 1));
    std::string token;
    while (s >> token) {
      while (!token.empty() && token.back() == ')') token.pop_back();
      try {
        v.push_back(std::stod(token));
      } catch (...) {
      }
    }
    return v;
  };
  bool euler = false;
  while (std::getline(in, line)) {
    if (line.rfind("(Transform ", 0) == 0) euler = line.find("EulerTransform") != std::string::npos;
    if (line.rfind("(TransformParameters ", 0) == 0) parameters = numbers(line);
    if (line.rfind("(CenterOfRotationPoint ", 0) == 0) center = numbers(line);
  }
  if (!euler || parameters.size() != 6 || center.size() != 3) throw InputError(path, "not an elastix EulerTransform file");
  // elastix's EulerTransform is ITK's Euler3DTransform (ZXY order), fixed -> moving.
  return RigidTransform::fromEuler({parameters[0], parameters[1], parameters[2]}, {center[0], center[1], center[2]},
                                   {parameters[3], parameters[4], parameters[5]});
}

} // namespace tv::bench
