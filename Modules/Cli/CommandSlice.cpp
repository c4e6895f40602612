// tumorvis slice --volume V [--overlay INDEX] [--timepoint 1|2] [--plane axial|coronal|sagittal]
//   [--position X,Y,Z] [--window W,L | --preset brain|t2|pet-suv] [--size N] [--nearest]
//   [--fuse PET_VOLUME [--fuse-window W,L] [--fuse-opacity A] [--fuse-transform T.tfm]]
//   [--opacity A] [--contours] [--change-mask T1|T2|PET] [--no-annotations] -o OUT.png [--json]
// One 2D view headless, resliced along the patient axes in the radiological convention (the
// code the workstation and `tumorvis compare` use).
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Comparison/SliceImage.h"
#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "Core/RigidTransform.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"
#include "Slicing/DisplayVolume.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace tv::cli {

namespace {


nlohmann::json point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

nlohmann::json numberOrNull(float v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

int runSlice(int argc, char** argv) {
  Arguments args(argc, argv, 2,
                 {"--volume", "--overlay", "--timepoint", "--plane", "--position", "--window", "--preset", "--size", "--fuse", "--fuse-window",
                  "--fuse-opacity", "--fuse-transform", "--opacity", "--change-mask", "-o"},
                 {"--json", "--nearest", "--no-annotations", "--contours"});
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
  const std::optional<std::string> preset = args.value("--preset");
  if (preset && window) throw UsageError{"--window and --preset exclude each other"};
  if (preset && std::find(windowPresetNames().begin(), windowPresetNames().end(), *preset) == windowPresetNames().end())
    throw UsageError{"--preset takes brain, t2 or pet-suv, not '" + *preset + "'"};
  const std::optional<std::string> fusePath = args.value("--fuse");
  std::optional<std::pair<double, double>> fuseWindow;
  if (auto w = args.value("--fuse-window")) {
    fuseWindow = parsePair(*w, "--fuse-window", -1e9, 1e9);
    if (fuseWindow->first <= 0) throw UsageError{"--fuse-window takes WIDTH,LEVEL with a width > 0"};
  }
  if (auto a = args.value("--fuse-opacity")) request.fusionOpacity = parseNumber(*a, "--fuse-opacity", 0, 1);
  if (!fusePath && (fuseWindow || args.value("--fuse-opacity") || args.value("--fuse-transform")))
    throw UsageError{"--fuse-window, --fuse-opacity and --fuse-transform need --fuse PET_VOLUME"};
  if (auto a = args.value("--opacity")) request.maskOpacity = parseNumber(*a, "--opacity", 0, 1);
  request.maskContours = args.flag("--contours");
  if (auto m = args.value("--change-mask")) {
    if (*m == "T1") request.changeMask = 1;
    else if (*m == "T2") request.changeMask = 2;
    else if (*m == "PET") request.changeMask = 4;
    else throw UsageError{"--change-mask takes T1, T2 or PET, not '" + *m + "'"};
  }
  if ((request.maskContours || request.changeMask || args.value("--opacity")) && !args.value("--overlay"))
    throw UsageError{"--opacity, --contours and --change-mask need --overlay INDEX"};

  TerminalProgress progress;
  const DisplayVolume display = loadDisplayVolume(*volumePath, "", progress);
  const ImageF& volume = display.image;
  const Geometry& g = volume.geometry;
  std::optional<DisplayVolume> fusion;
  if (fusePath) {
    if (auto t = args.value("--fuse-transform")) request.fusionTransform = readItkTransform(*t);
    fusion = loadDisplayVolume(*fusePath, "", progress);
    request.fusion = &fusion->image;
    const ValueWindow fw = fuseWindow ? ValueWindow::fromWidthLevel(fuseWindow->first, fuseWindow->second) : defaultWindow(*fusion);
    request.fusionLo = fw.lo;
    request.fusionHi = fw.hi;
  }
  std::optional<ImageU8> overlay;
  if (auto path = args.value("--overlay")) {
    if (!isNiftiPath(*path)) throw InputError(*path, "the overlay must be a NIfTI tumor index or mask (.nii, .nii.gz)");
    overlay = readNiftiMask(*path);
    request.index = &*overlay;
  }
  request.background = &volume;
  request.through = position.value_or(g.centre());
  // A plane beyond the volume would be a black image that looks like a result.
  const PatientSliceGrid extent = patientSliceGrid(g, request.axis, request.through);
  const double lo = extent.firstSlice - 0.5 * extent.sliceStep, hi = lo + extent.sliceCount * extent.sliceStep;
  const int axis = int(request.axis);
  if (request.through[axis] < lo || request.through[axis] > hi)
    throw InputError("--position", "the " + plane + " plane at " + std::to_string(request.through[axis]) + " mm (LPS " + "xyz"[axis] +
                                       ") lies outside the volume (" + std::to_string(lo) + ".." + std::to_string(hi) + " mm)");
  std::string windowSource = display.dicomWindow ? "dicom" : display.suv ? "preset pet-suv" : "value range";
  ValueWindow shown = defaultWindow(display);
  if (window) shown = ValueWindow::fromWidthLevel(window->first, window->second), windowSource = "option";
  if (preset) {
    try {
      shown = windowPreset(*preset, volume, display.suv);
    } catch (const InputError& e) {
      throw InputError(*volumePath, "--preset " + e.problem());
    }
    windowSource = "preset " + *preset;
  }
  request.windowLo = shown.lo;
  request.windowHi = shown.hi;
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
  report["window"] = {{"width", request.windowHi - request.windowLo}, {"level", 0.5 * (request.windowLo + request.windowHi)},
                      {"source", windowSource}};
  report["value_unit"] = display.unit;
  if (fusion)
    report["fusion"] = {{"volume", *fusePath},
                        {"unit", fusion->unit},
                        {"window", {{"width", request.fusionHi - request.fusionLo}, {"level", 0.5 * (request.fusionLo + request.fusionHi)}}},
                        {"opacity", request.fusionOpacity},
                        {"colour_map", "hot"}};
  if (request.index)
    report["masks"] = {{"opacity", request.maskOpacity},
                       {"contours", request.maskContours},
                       {"change_mask", request.changeMask == 1 ? "T1" : request.changeMask == 2 ? "T2" : request.changeMask == 4 ? "PET" : ""}};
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
