// tumorvis info PATH: every series found, with geometry, pixel type, value range
// and warnings, and every SEG / RTSTRUCT object with its segments and referenced series.
#include "Commands.h"
#include "TerminalProgress.h"

#include "IO/VolumeSource.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

nlohmann::json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json describeJson(const VolumeDescription& v, const ValueRange& range) {
  nlohmann::json direction = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) direction.push_back(v.geometry.direction[c][r]); // row-major, columns = axes
  nlohmann::json j = {{"uid", v.uid},
                      {"modality", v.modality},
                      {"description", v.description},
                      {"source", v.source},
                      {"dimensions", {v.geometry.size[0], v.geometry.size[1], v.geometry.size[2]}},
                      {"spacing", vec3(v.geometry.spacing)},
                      {"origin", vec3(v.geometry.origin)},
                      {"direction", direction},
                      {"pixel_type", v.pixelType},
                      {"value_range", {range.min, range.max}},
                      {"warnings", v.warnings}};
  if (v.suv) j["suv"] = {{"available", v.suv->available}, {"factor", v.suv->factor}, {"units", v.suv->units}, {"reason", v.suv->reason}};
  return j;
}

void printText(const VolumeDescription& v, const ValueRange& range) {
  const Geometry& g = v.geometry;
  std::printf("Series %s\n", v.uid.c_str());
  std::printf("  modality     %s\n  description  %s\n  source       %s\n", v.modality.c_str(), v.description.c_str(),
              v.source.c_str());
  std::printf("  dimensions   %zu x %zu x %zu\n", g.size[0], g.size[1], g.size[2]);
  std::printf("  spacing      %.6g %.6g %.6g mm\n", g.spacing.x, g.spacing.y, g.spacing.z);
  std::printf("  origin       %.6g %.6g %.6g mm (LPS)\n", g.origin.x, g.origin.y, g.origin.z);
  for (int c = 0; c < 3; ++c)
    std::printf("  axis %c       %.6f %.6f %.6f\n", "ijk"[c], g.direction[c].x, g.direction[c].y, g.direction[c].z);
  std::printf("  pixel type   %s\n  value range  %g .. %g\n", v.pixelType.c_str(), range.min, range.max);
  if (v.suv) std::printf("  SUV          %s (%s)\n", v.suv->available ? "available" : "not available", v.suv->reason.c_str());
  for (const auto& w : v.warnings) std::printf("  warning: %s\n", w.c_str());
}

nlohmann::json segmentationJson(const SegmentationObject& o) {
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : o.segments)
    segments.push_back({{"number", s.number}, {"label", s.label}, {"algorithm_type", s.algorithmType}, {"frames", s.frameCount}});
  nlohmann::json j = {{"path", o.path},
                      {"kind", o.kind},
                      {"referenced_series", o.referencedSeriesUid},
                      {"frame_of_reference", o.frameOfReferenceUid},
                      {"series_uid", o.seriesInstanceUid},
                      {"segments", segments}};
  if (o.kind == "SEG") j["segmentation_type"] = o.segmentationType;
  return j;
}

void printSegmentation(const SegmentationObject& o) {
  std::printf("%s %s\n", o.kind == "SEG" ? "Segmentation" : "Structure set", o.path.c_str());
  std::printf("  kind         %s%s%s\n", o.kind.c_str(), o.segmentationType.empty() ? "" : " ", o.segmentationType.c_str());
  std::printf("  references   series %s\n", o.referencedSeriesUid.empty() ? "(none named)" : o.referencedSeriesUid.c_str());
  if (!o.frameOfReferenceUid.empty()) std::printf("               frame of reference %s\n", o.frameOfReferenceUid.c_str());
  for (const auto& s : o.segments)
    std::printf("  %s %3d  %s (%s, %zu %s)\n", o.kind == "SEG" ? "segment" : "ROI    ", s.number, s.label.c_str(),
                s.algorithmType.empty() ? "-" : s.algorithmType.c_str(), s.frameCount,
                o.kind == "SEG" ? "frames" : "closed contours");
}

struct InfoOptions {
  std::string path;
  bool json = false;
};

void declare(CLI::App& command, InfoOptions& o) {
  addPositional(command, "PATH", o.path, "a DICOM file or folder (scanned recursively) or a NIfTI file");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int run(const InfoOptions& o) {
  TerminalProgress progress;
  const VolumeListing listing = describeVolumes(o.path, progress);
  nlohmann::json out;
  out["series"] = nlohmann::json::array();
  for (const VolumeDescription& v : listing.volumes) {
    const ImageF image = loadVolume(listing, v.uid, progress);
    const ValueRange range = valueRange(image);
    if (o.json) out["series"].push_back(describeJson(v, range));
    else printText(v, range);
  }
  out["segmentations"] = nlohmann::json::array();
  for (const SegmentationObject& object : listing.segmentations) {
    if (o.json) out["segmentations"].push_back(segmentationJson(object));
    else printSegmentation(object);
  }
  if (o.json) {
    out["skipped"] = listing.skipped;
    // DICOM strings arrive as UTF-8 (IO converts them); file names are the file system's
    // bytes, which may be Latin-1: those are written as U+FFFD, not an internal error.
    std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  } else {
    for (const auto& s : listing.skipped) std::printf("skipped %s\n", s.c_str());
  }
  return 0;
}

} // namespace

void addInfoCommand(CommandTable& table) {
  table.add(table.top(), "info",
            "every series in a DICOM file or folder, or a NIfTI file: modality, geometry (LPS), pixel type, value range, "
            "warnings; SEG and RTSTRUCT objects with their segments",
            declare, run);
}

} // namespace tv::cli
