#pragma once
/// RT Structure Set (dcmrt): the ROIs for a listing, and one ROI's CLOSED_PLANAR contours
/// rasterised on a reference series' slices (rules in Segmentation.h). Internal to Logic/IO.
#include "IO/Segmentation.h"

class DcmItem;

namespace tv {

/// Fills referenced series, frame of reference and segments (ROIs) of an RTSTRUCT dataset.
void inspectRtStruct(DcmItem& dataset, SegmentationObject& object);

ImageU8 readRtStructMask(const SegmentationObject& object, int roiNumber, const DicomSeries& reference,
                         std::vector<std::string>& warnings);

} // namespace tv
