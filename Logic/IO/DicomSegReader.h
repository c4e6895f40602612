#pragma once
/// One segment of a DICOM Segmentation (dcmseg) as a mask on a reference series' grid; the
/// placement rules are those of Segmentation.h. Internal to Logic/IO (readSegmentationMask).
#include "IO/Segmentation.h"

namespace tv {

ImageU8 readDicomSegMask(const SegmentationObject& object, int segmentNumber, const DicomSeries& reference,
                         std::vector<std::string>& warnings);

} // namespace tv
