#pragma once
/// Registration accuracy on a sample study: every series registered to the reference T1,
/// target registration error (mean, max over brain voxels) against truth.json, and time.
#include "Core/Progress.h"
#include "Core/RigidTransform.h"
#include "Registration/RigidRegistration.h"

#include <string>
#include <vector>

namespace tv::bench {

struct RegistrationCase {
  std::string timePoint, series; ///< e.g. "tp1", "PET"
  RigidTransform truth;          ///< reference -> series
  std::string movingFolder;
};

struct RegistrationRow {
  std::string method;            ///< "tumorvis" or "elastix"
  std::string timePoint, series;
  double treMeanMm = 0, treMaxMm = 0, seconds = 0;
  unsigned iterations = 0;
};

/// The cases of a sample study (every series but the reference), with the true transforms.
std::vector<RegistrationCase> registrationCases(const std::string& studyFolder);
/// Brain points for TRE: voxel centres of the brain-extracted Colin27 (ch2bet) above 0,
/// every `stride`-th voxel along each axis.
std::vector<glm::dvec3> brainPoints(const std::string& brainMaskPath, int stride = 2);

RegistrationRow runTumorvisCase(const RegistrationCase& c, const ImageF& reference, const std::vector<glm::dvec3>& brain,
                                const RigidRegistrationSettings& settings, ProgressReporter& progress = silentProgress());

/// The same case registered to the T1 of its own time point, then composed with the
/// (given) reference -> own-T1 transform: the within-session route.
RegistrationRow runTumorvisCaseViaOwnT1(const RegistrationCase& c, const ImageF& ownT1, const RigidTransform& referenceToOwnT1,
                                        const std::vector<glm::dvec3>& brain, const RigidRegistrationSettings& settings,
                                        ProgressReporter& progress = silentProgress());

/// Reads an elastix EulerTransform parameter file (TransformParameters.0.txt) as a
/// fixed -> moving rigid transform.
RigidTransform readElastixEulerTransform(const std::string& path);

} // namespace tv::bench
