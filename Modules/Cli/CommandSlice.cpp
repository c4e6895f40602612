// tumorvis slice --volume V [--overlay INDEX] [--timepoint 1|2] [--plane axial|coronal|sagittal]
//   [--position X,Y,Z] [--window W,L] [--size N] [--nearest] [--no-annotations] -o OUT.png [--json]
// One 2D view headless, resliced along the patient axes in the radiological convention (the
// code the workstation and `tumorvis compare` use).
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Comparison/SliceImage.h"
#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace tv::cli {

namespace {


nlohmann::json point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

nlohmann::json numberOrNull(float v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

int runSlice(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--volume", "--overlay", "--timepoint", "--plane", "--position", "--window", "--size", "-o"},
                 {"--json", "--nearest", "--no-annotations"});
  const auto volumePath = args.value("--volume");
  const auto output = args.value("-o");
  if (!volumePath || !output) throw UsageError{"slice needs --volume V and -o OUT.png"};
  checkOutputFile(*output);
  // Every number is checked before any file is read: a typo costs nothing.
  SliceRequest request;
  const std::string plane = args.value("--plane").value_or("axial");
  if (plane == "axial") request.axis = SliceAxis::Axial;
  else if (plane == "coronal") request.axis = SliceAxis::Coronal;
  else if (plane == "sagittal") request.axis = SliceAxis::Sagittal;
  else throw UsageError{"--plane takes axial, coronal or sagittal, not '" + plane + "'"};
  std::optional<glm::dvec3> position;
  if (auto p = args.value("--position")) {
    const std::vector<double> v = parseNumbers(*p, 3, "--position", -1e6, 1e6);
    position = glm::dvec3(v[0], v[1], v[2]);
  }
  std::optional<std::pair<double, double>> window;
  if (auto w = args.value("--window")) {
    window = parsePair(*w, "--window", -1e9, 1e9);
    if (window->first <= 0) throw UsageError{"--window takes WIDTH,LEVEL with a width > 0"};
  }
  if (auto size = args.value("--size")) {
    request.longSide = int(parseInteger(*size, "--size", 16, 4096));
  }
  if (auto tp = args.value("--timepoint")) {
    request.timePoint = int(parseInteger(*tp, "--timepoint", 1, 2)) - 1;
  }
  if (args.flag("--nearest")) request.interpolation = SliceInterpolation::Nearest;
  request.annotate = !args.flag("--no-annotations");

  TerminalProgress progress;
  const ImageF volume = loadVolume(describeVolumes(*volumePath, progress), "", progress);
  const Geometry& g = volume.geometry;
  std::optional<ImageU8> overlay;
  if (auto path = args.value("--overlay")) {
    if (!isNiftiPath(*path)) throw InputError(*path, "the overlay must be a NIfTI tumor index or mask (.nii, .nii.gz)");
    overlay = readNiftiMask(*path);
    request.index = &*overlay;
  }
  request.background = &volume;
  request.through = position.value_or(g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5));
  // A plane beyond the volume would be a black image that looks like a result.
  const PatientSliceGrid extent = patientSliceGrid(g, request.axis, request.through);
  const double lo = extent.firstSlice - 0.5 * extent.sliceStep, hi = lo + extent.sliceCount * extent.sliceStep;
  const int axis = int(request.axis);
  if (request.through[axis] < lo || request.through[axis] > hi)
    throw InputError("--position", "the " + plane + " plane at " + std::to_string(request.through[axis]) + " mm (LPS " + "xyz"[axis] +
                                       ") lies outside the volume (" + std::to_string(lo) + ".." + std::to_string(hi) + " mm)");
  const ValueRange range = valueRange(volume);
  request.windowLo = window ? window->second - 0.5 * window->first : range.min;
  request.windowHi = window ? window->second + 0.5 * window->first : std::max(range.max, range.min + 1e-6f);
  const SliceResult slice = renderSlice(request);
  writePng(slice.image, *output);

  const PatientSliceGrid& grid = slice.grid;
  const auto corners = grid.corners();
  nlohmann::json report;
  report["output"] = *output;
  report["plane"] = plane;
  report["position_mm"] = point(request.through);
  report["slice"] = {{"number", grid.sliceIndex() + 1}, {"count", grid.sliceCount}, {"step_mm", grid.sliceStep}};
  report["width"] = grid.width;
  report["height"] = grid.height;
  report["pixel_spacing_mm"] = grid.pixelSpacing;
  report["corners_lps"] = {{"top_left", point(corners[0])}, {"top_right", point(corners[1])}, {"bottom_right", point(corners[2])},
                           {"bottom_left", point(corners[3])}};
  report["first_pixel_centre_lps"] = point(grid.origin);
  report["right_lps"] = point(grid.right);
  report["down_lps"] = point(grid.down);
  report["value_range"] = {numberOrNull(slice.valueMin), numberOrNull(slice.valueMax)};
  report["window"] = {{"width", request.windowHi - request.windowLo}, {"level", 0.5 * (request.windowLo + request.windowHi)}};
  const SliceAnnotation& a = slice.annotation;
  report["edges"] = {{"left", std::string(1, a.left)}, {"right", std::string(1, a.right)}, {"top", std::string(1, a.top)},
                     {"bottom", std::string(1, a.bottom)}};
  if (args.flag("--json")) std::cout << report.dump(2) << std::endl;
  else
    std::cout << "slice: " << *output << " " << plane << " " << a.position << " " << a.slice << ", " << grid.width << "x" << grid.height
              << " pixels of " << grid.pixelSpacing << " mm\n";
  return 0;
}

} // namespace tv::cli
