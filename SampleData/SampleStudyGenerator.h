#pragma once
/// `tumorvis sample-data OUTDIR [--seed N]`: writes the two-time-point sample study, deterministically.
///   OUTDIR/study.json            manifest: patient, time points, series folders, masks
///   OUTDIR/truth.json            true transforms, region sizes in reference space, components,
///                                changes between time points, PET SUV facts
///   OUTDIR/tp1|tp2/T1|T2|PET/    DICOM series (one DICOM study per time point)
///   OUTDIR/masks/tpN_M.nii.gz    tumor masks in the space of their own series
///   OUTDIR/truth/*.tfm           true fixed->moving transforms (ITK files)
///   OUTDIR/truth/index_reference.nii.gz  tumor index built with the true transforms
/// The folder appears complete or not at all. study.json lists every file the generator
/// wrote (`files`); an existing OUTDIR is regenerated only when it holds nothing else.
#include "Core/Progress.h"

#include <cstdint>
#include <string>

namespace tv::sample {

struct SampleStudyOptions {
  std::string t1Path; ///< the Colin27 T1 (ch2.nii.gz of Debian's mricron-data)
  /// 0: the sample study; another: another synthetic patient (see makeSampleStudyDesign).
  std::uint64_t seed = 0;
  /// The brain-extracted T1 on the same grid (ch2bet.nii.gz): its non-zero voxels become the
  /// reference T1's brain mask (masks/tp1_brain.nii.gz, study.json "brain_mask"); empty: none.
  std::string brainPath = TUMORVIS_CH2BET_PATH;
};

void generateSampleStudy(const std::string& outputFolder, const SampleStudyOptions& options,
                         ProgressReporter& progress = silentProgress());

} // namespace tv::sample
