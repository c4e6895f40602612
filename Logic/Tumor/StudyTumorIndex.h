#pragma once
/// The tumor index of a study folder (study.json): every series registered to the
/// reference T1 (or the given transforms used), every mask checked against its series'
/// grid and resampled into reference space. Series the study does not have are skipped:
/// no transform is needed or written for them, and their bits stay empty.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/StudyManifest.h"
#include "Registration/RigidRegistration.h"
#include "Tumor/TumorIndex.h"

#include <array>
#include <string>

namespace tv {

struct StudyTumorIndexOptions {
  /// Folder with "<tp>_<series>_from_reference.tfm" files (the sample study's truth/):
  /// used instead of registering. Empty: register.
  std::string transformsFolder;
  RigidRegistrationSettings registration;
  /// Resolution matching for PET (see RigidRegistrationSettings): measured on the sample
  /// study, 4 mm brings the PET error from 0.4-0.6 mm down to 0.13-0.36 mm.
  double petResolutionMatchingMm = 4.0;
};

struct StudyTumorIndex {
  ImageU8 index;
  Geometry reference;
  std::array<RigidTransform, kTumorIndexBits> referenceToSeries; ///< by bit (kind + 3 * timePoint)
  std::array<RigidRegistrationResult, kTumorIndexBits> registrations; ///< empty for given or identity transforms
  std::array<bool, kTumorIndexBits> present{}; ///< by bit: the study has that series (else its bit stays empty)
};

/// Writes the reference-to-series transforms as "<tp>_<series>_from_reference.tfm" (what
/// StudyTumorIndexOptions::transformsFolder reads back); creates the folder.
void writeStudyTransforms(const StudyManifest& study, const StudyTumorIndex& index, const std::string& folder);
/// Whether a folder holds every transform a study needs.
bool hasStudyTransforms(const StudyManifest& study, const std::string& folder);

StudyTumorIndex buildStudyTumorIndex(const StudyManifest& study, const StudyTumorIndexOptions& options = {},
                                     ProgressReporter& progress = silentProgress());

} // namespace tv
