// tumorvis slice: `tumorvis slice --help` lists the options (declared below).
// One 2D view headless, resliced along the patient axes in the radiological convention (the
// code the workstation and `tumorvis compare` use).
#include "Commands.h"
#include "TerminalProgress.h"

#include "Comparison/ChangeSurface.h"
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

/// --window and --fuse-window: WIDTH,LEVEL with a width > 0.
std::pair<double, double> parseWindow(const std::string& text, const std::string& option) {
  const auto window = parsePair(text, option, -1e9, 1e9);
  if (window.first <= 0) throw UsageError{option + " takes WIDTH,LEVEL with a width > 0"};
  return window;
}

struct SliceOptions {
  std::string volume, output;
  std::optional<std::string> overlay, preset, fuse, fuseTransform;
  SliceAxis axis = SliceAxis::Axial;
  std::optional<std::vector<double>> position;
  std::optional<std::pair<double, double>> window, fuseWindow;
  std::optional<int> longSide, timePoint;
  std::optional<double> fuseOpacity, opacity;
  int changeMask = 0; ///< --change-mask: 1, 2 or 4
  bool nearest = false, noAnnotations = false, contours = false, json = false;
};

void declare(CLI::App& command, SliceOptions& o) {
  addText(command, "--volume", "V", o.volume, "a NIfTI file or a DICOM series folder")->required();
  addText(command, "--overlay", "INDEX", o.overlay, "a tumor index or mask drawn over it in the overlap colours");
  addInteger(command, "--timepoint", "1|2", o.timePoint, 1, 2, "the overlay's time point (default 1)");
  addChoice(command, "--plane", "PLANE", o.axis,
            std::vector<std::pair<std::string, SliceAxis>>{
                {"axial", SliceAxis::Axial}, {"coronal", SliceAxis::Coronal}, {"sagittal", SliceAxis::Sagittal}},
            "the plane, along the patient axes (radiological convention)");
  addNumbers(command, "--position", "X,Y,Z", o.position, 3, -1e6, 1e6, "a point of the plane in mm, LPS (default: the volume centre)");
  addParsed(
      command, "--window", "W,L", o.window, [](const std::string& text) { return parseWindow(text, "--window"); },
      "window width (> 0) and level (default: the series' DICOM window, else SUV 0-6 for a PET in SUV, else the value range)");
  addChoice(command, "--preset", "PRESET", o.preset, windowPresetNames(), "a window preset instead of --window");
  addInteger(command, "--size", "N", o.longSide, 16, 4096, "pixels of the image's longer side");
  addFlag(command, "--nearest", o.nearest, "nearest-neighbour instead of linear interpolation");
  addText(command, "--fuse", "PET_VOLUME", o.fuse, "a PET drawn over the volume in the hot colour map");
  addParsed(
      command, "--fuse-window", "W,L", o.fuseWindow, [](const std::string& text) { return parseWindow(text, "--fuse-window"); },
      "the PET's window (default: its DICOM window, else SUV 0-6)");
  addNumber(command, "--fuse-opacity", "A", o.fuseOpacity, 0, 1, "the PET's opacity (default 0.5)");
  addText(command, "--fuse-transform", "T.tfm", o.fuseTransform, "maps the volume's points to the PET's");
  addNumber(command, "--opacity", "A", o.opacity, 0, 1, "the overlay's opacity (default 0.45)");
  addFlag(command, "--contours", o.contours, "the overlay as outlines only");
  std::vector<std::pair<std::string, int>> masks;
  for (int mask : {1, 2, 4}) masks.emplace_back(changeMaskName(mask), mask);
  addChoice(command, "--change-mask", "MASK", o.changeMask, masks,
            "also the outlines of one mask at both time points (1 solid, 2 dashed)");
  addFlag(command, "--no-annotations", o.noAnnotations, "no orientation letters, position, slice number or scale bar");
  addText(command, "-o", "OUT.png", o.output, "the image")->required();
  addFlag(command, "--json", o.json, "JSON on stdout: the plane's geometry in LPS, window, value range");
}

int run(const SliceOptions& o) {
  const std::string& output = o.output;
  checkOutputFile(output);
  // Every number is checked before any file is read: a typo costs nothing.
  SliceRequest request;
  request.axis = o.axis;
  const std::string plane = o.axis == SliceAxis::Axial ? "axial" : o.axis == SliceAxis::Coronal ? "coronal" : "sagittal";
  std::optional<glm::dvec3> position;
  if (auto p = o.position) position = glm::dvec3((*p)[0], (*p)[1], (*p)[2]);
  const auto& window = o.window;
  if (o.longSide) request.longSide = *o.longSide;
  if (o.timePoint) request.timePoint = *o.timePoint - 1;
  if (o.nearest) request.interpolation = SliceInterpolation::Nearest;
  request.annotate = !o.noAnnotations;
  const std::optional<std::string>& preset = o.preset;
  if (preset && window) throw UsageError{"--window and --preset exclude each other"};
  const std::optional<std::string>& fusePath = o.fuse;
  const auto& fuseWindow = o.fuseWindow;
  if (o.fuseOpacity) request.fusionOpacity = *o.fuseOpacity;
  if (!fusePath && (fuseWindow || o.fuseOpacity || o.fuseTransform))
    throw UsageError{"--fuse-window, --fuse-opacity and --fuse-transform need --fuse PET_VOLUME"};
  if (o.opacity) request.maskOpacity = *o.opacity;
  request.maskContours = o.contours;
  request.changeMask = o.changeMask;
  if ((request.maskContours || request.changeMask || o.opacity) && !o.overlay)
    throw UsageError{"--opacity, --contours and --change-mask need --overlay INDEX"};

  TerminalProgress progress;
  const DisplayVolume display = loadDisplayVolume(o.volume, "", progress);
  const ImageF& volume = display.image;
  const Geometry& g = volume.geometry;
  std::optional<DisplayVolume> fusion;
  if (fusePath) {
    if (auto t = o.fuseTransform) request.fusionTransform = readItkTransform(*t);
    fusion = loadDisplayVolume(*fusePath, "", progress);
    request.fusion = &fusion->image;
    const ValueWindow fw = fuseWindow ? ValueWindow::fromWidthLevel(fuseWindow->first, fuseWindow->second) : defaultWindow(*fusion);
    request.fusionLo = fw.lo;
    request.fusionHi = fw.hi;
  }
  std::optional<ImageU8> overlay;
  if (auto path = o.overlay) {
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
      throw InputError(o.volume, "--preset " + e.problem());
    }
    windowSource = "preset " + *preset;
  }
  request.windowLo = shown.lo;
  request.windowHi = shown.hi;
  const SliceResult slice = renderSlice(request);
  writePng(slice.image, output);

  const PatientSliceGrid& grid = slice.grid;
  const auto corners = grid.corners();
  nlohmann::json report;
  report["output"] = output;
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
  if (o.json) std::cout << report.dump(2) << std::endl;
  else
    std::cout << "slice: " << output << " " << plane << " " << a.position << " " << a.slice << ", " << grid.width << "x" << grid.height
              << " pixels of " << grid.pixelSpacing << " mm\n";
  return 0;
}

} // namespace

void addSliceCommand(CommandTable& table) {
  table.add(table.top(), "slice",
            "one labelled 2D view of a NIfTI file or DICOM series resliced along the patient axes (radiological), with "
            "overlay, PET fusion and window",
            declare, run);
}

} // namespace tv::cli
