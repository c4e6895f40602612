#pragma once
/// The masks of one time point of a tumor index as DICOM SEG segments: by default one segment
/// per mask (T1, T2, PET: bits 0-2 at time point 1, 3-5 at time point 2, see TumorIndex.h),
/// with `regions` the seven exclusive overlap regions (T1, T2, PET, T1+T2, ...). Colours are the
/// project's (T1 red, T2 green, PET blue, overlaps their sums). Empty masks get no segment.
#include "IO/DicomSegWriter.h"

namespace tv {

/// `index` must lie on reference's grid (InputError naming indexPath otherwise). `timePoint` is 1 or 2.
/// InputError when no mask of that time point holds a voxel.
DicomSegDocument tumorIndexSegDocument(const ImageU8& index, const std::string& indexPath, const DicomSeries& reference,
                                       int timePoint, bool regions);

} // namespace tv
