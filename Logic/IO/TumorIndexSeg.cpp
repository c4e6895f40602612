#include "IO/TumorIndexSeg.h"

#include "Core/Error.h"
#include "Tumor/OverlapStatistics.h"
#include "Tumor/TumorIndex.h"

namespace tv {

DicomSegDocument tumorIndexSegDocument(const ImageU8& index, const std::string& indexPath, const DicomSeries& reference,
                                       int timePoint, bool regions) {
  if (timePoint != 1 && timePoint != 2) throw InputError(indexPath, "time point must be 1 or 2");
  checkMaskMatchesImage(index.geometry, reference.geometry, indexPath);
  DicomSegDocument document = segDocumentFor(reference);
  document.seriesDescription = std::string("Tumorvis ") + (regions ? "overlap regions" : "masks") + ", time point " +
                               std::to_string(timePoint);
  const int shift = 3 * (timePoint - 1);
  // The index's grid matched within tolerance: take its voxels on the reference's exact grid.
  ImageU8 mask(reference.geometry, 0);
  auto add = [&](const std::string& label, int code, auto inside) {
    for (std::size_t v = 0; v < index.voxels.size(); ++v) mask.voxels[v] = inside((index.voxels[v] >> shift) & 7) ? 1 : 0;
    const std::size_t before = document.frames.size();
    addMaskFrames(document, int(document.segments.size()) + 1, mask, reference);
    if (document.frames.size() == before) return; // empty: no segment without frames
    DicomSegSegment segment;
    segment.label = label;
    segment.rgb = glm::dvec3(code & 1, (code >> 1) & 1, (code >> 2) & 1);
    segment.algorithmName = regions ? "Tumorvis overlap regions" : "Tumorvis tumor index";
    document.segments.push_back(segment);
  };
  if (regions) {
    for (const int code : {1, 2, 4, 3, 5, 6, 7}) add(overlapRegionName(code), code, [code](int bits) { return bits == code; });
  } else {
    static const char* labels[] = {"T1", "T2", "PET"};
    for (int kind = 0; kind < 3; ++kind)
      add(labels[kind], 1 << kind, [kind](int bits) { return (bits >> kind) & 1; });
  }
  if (document.segments.empty())
    throw InputError(indexPath, "no mask of time point " + std::to_string(timePoint) + " holds a voxel");
  return document;
}

} // namespace tv
