#pragma once
/// Reads the pixels of a scanned DICOM series into a float volume in LPS geometry:
/// per-slice rescale slope/intercept applied, 8/16/32-bit signed and unsigned, any byte
/// order, multi-frame, and the compressed transfer syntaxes DCMTK decodes (JPEG, JPEG-LS,
/// RLE); other codecs give a clear "codec unavailable" error. The size is checked against
/// the caps and the available memory before anything is allocated.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/DicomSeries.h"

namespace tv {

ImageF readDicomVolume(const DicomSeries& series, ProgressReporter& progress = silentProgress());

} // namespace tv
