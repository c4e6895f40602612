// tumorvis compare: the TumorComparison views without a display, what the workstation shows,
// as files. `tumorvis compare --help` lists the options (declared below).
#include "Commands.h"
#include "TerminalProgress.h"

#include "Comparison/TumorComparison.h"
#include "Core/PendingFile.h"
#include "Rendering/VolumeRenderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <chrono>
#include <vector>
#include <iostream>

namespace tv::cli {

namespace {

struct CompareOptions {
  std::string study, prefix, transforms;
  ImageSize size{384, 384};
  int repeat = 1;
  std::optional<int> timePoint;
  std::optional<std::vector<double>> lens;
  int changeMask = 0; ///< --change-region: 1, 2 or 4; 0: the mask that changed most
  std::optional<double> heightMap;
  bool changeArrows = false, changeSkeleton = false, json = false;
};

void declare(CLI::App& command, CompareOptions& o) {
  std::vector<std::pair<std::string, int>> masks;
  for (int mask : {1, 2, 4}) masks.emplace_back(changeMaskName(mask), mask);
  addText(command, "--study", "DIR", o.study, "the study folder")->required();
  addText(command, "--transforms", "DIR", o.transforms, "the study's *_from_reference.tfm files instead of registering");
  addSize(command, "--size", o.size, 16, 4096, true, "the 3D views' size in pixels");
  addInteger(command, "--timepoint", "1|2", o.timePoint, 1, 2, "the time point shown (default 1)");
  addParsed(
      command, "--lens", "X,Y,Z,R", o.lens,
      [](const std::string& text) {
        std::vector<double> lens = parseNumbers(text, 4, "--lens", -1e5, 1e5);
        LinkedState::checkLensRadius(lens[3], "--lens radius"); // the one lens rule (GUI, CLI, Python)
        return lens;
      },
      "the lens centre (LPS mm, each in -100000..100000) and radius R in 1..1000 mm (default: the union's centre of mass, "
      "radius 20 mm)");
  addChoice(command, "--change-region", "MASK", o.changeMask, masks, "the change closeup's mask (default: the one that changed most)");
  addFlag(command, "--change-arrows", o.changeArrows, "the change closeup's arrows");
  addFlag(command, "--change-skeleton", o.changeSkeleton, "the change closeup's skeleton");
  addNumber(command, "--change-height-map", "F", o.heightMap, 0.1, 20, "the change closeup's height map with exaggeration F");
  addInteger(command, "--repeat", "N", o.repeat, 1, 100, "render each view N times and report the median frame time");
  addText(command, "-o", "PREFIX", o.prefix, "writes PREFIX{tcv,tic,axial,coronal,sagittal,ellipsoids,change}.png")->required();
  addFlag(command, "--json", o.json, "JSON on stdout: region sizes, the lens, frame times, the change");
}

int run(const CompareOptions& o) {
  const std::string& prefix = o.prefix;
  for (const char* name : {"tcv", "tic", "axial", "coronal", "sagittal", "ellipsoids", "change"}) checkOutputFile(prefix + name + ".png");
  // Every option is checked before the study is loaded.
  const int width = o.size.width, height = o.size.height;
  const int repeat = o.repeat;
  const int timePoint = o.timePoint.value_or(0);
  const auto& lens = o.lens;
  const int changeMask = o.changeMask;
  const double heightMap = o.heightMap.value_or(0); // 0: off
  TerminalProgress progress;
  TumorComparison module;
  module.loadStudy(o.study, o.transforms, progress);
  if (timePoint != 0) {
    module.setTimePoint(timePoint - 1);
    module.setLens(module.unionCentre(), module.state().lensRadiusMm);
  }
  if (lens) module.setLens(glm::dvec3((*lens)[0], (*lens)[1], (*lens)[2]), (*lens)[3]);
  nlohmann::json report;
  // Median of `repeat` frames, idle (full) and as while dragging (2 mm steps, half size,
  // what the workstation's views render during a drag).
  auto median = [&](auto&& render) {
    std::vector<double> ms;
    for (int i = 0; i < repeat; ++i) {
      const auto start = std::chrono::steady_clock::now();
      render();
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
  };
  RenderResult tcv;
  CloseupResult tic;
  report["frame_ms"]["tcv"]["idle"] = median([&] { tcv = module.renderContextView(width, height, 0, progress); });
  report["frame_ms"]["tcv"]["dragging"] = median([&] { module.renderContextView(width / 2, height / 2, 2.0, progress); });
  report["frame_ms"]["tic"]["idle"] = median([&] { tic = module.renderCloseup(width, height, 0, progress); });
  report["frame_ms"]["tic"]["dragging"] = median([&] { module.renderCloseup(width / 2, height / 2, 2.0, progress); });
  // The change closeup of one mask from time point 1 to 2, with the closeup's camera and lens.
  if (changeMask) module.setChange(changeMask, module.state().changeFrom, module.state().changeTo);
  module.setChangeOptions(o.changeArrows, heightMap > 0, heightMap > 0 ? heightMap : module.state().changeExaggeration, o.changeSkeleton);
  const auto buildStart = std::chrono::steady_clock::now();
  const std::shared_ptr<const ChangeSurface> surface = module.changeSurface();
  const double buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - buildStart).count();
  ChangeCloseupResult change;
  report["frame_ms"]["change"]["idle"] = median([&] { change = module.renderChange(width, height, progress); });
  report["frame_ms"]["change"]["dragging"] = median([&] { module.renderChange(width / 2, height / 2, progress); });
  report["change"] = {{"region", changeMaskName(surface->mask)},
                      {"from_timepoint", surface->from + 1},
                      {"to_timepoint", surface->to + 1},
                      {"growth_voxels", surface->change.growthVoxels},
                      {"shrink_voxels", surface->change.shrinkVoxels},
                      {"median_mm", surface->change.medianMm},
                      {"max_mm", surface->change.maxMm},
                      {"colour_range_mm", change.rangeMm},
                      {"surface_ms", buildMs},
                      {"message", surface->message}};
  writePng(changeCloseupImage(change), prefix + "change.png");
  writePng({width, height, toSrgb8(tcv)}, prefix + "tcv.png");
  writePng({width, height, toSrgb8(tic.image)}, prefix + "tic.png");
  // The ellipsoid diagram is CPU-rendered: no X server or DISPLAY needed.
  RenderResult ellipsoids;
  report["frame_ms"]["ellipsoids"]["idle"] = median([&] { ellipsoids = module.renderEllipsoidDiagram(width, height, progress); });
  writePng({width, height, toSrgb8(ellipsoids)}, prefix + "ellipsoids.png");
  const char* names[3] = {"sagittal", "coronal", "axial"};
  // Along the patient axes, radiological, annotated (letters, position, scale bar).
  for (int a = 0; a < 3; ++a) writePng(module.renderSlice(SliceAxis(a), true).image, prefix + names[a] + ".png");
  const TimePointOverlap& s = module.statistics().timePoints[std::size_t(module.state().timePoint)];
  for (int code = 1; code < 8; ++code)
    report["regions"][overlapRegionName(code)] = {{"voxels", s.regions[std::size_t(code)].voxels}, {"ml", s.regions[std::size_t(code)].ml}};
  const glm::dvec3 c = module.state().lensCentre;
  report["lens"] = {{"centre", {c.x, c.y, c.z}}, {"radius_mm", module.state().lensRadiusMm}};
  if (o.json) std::cout << report.dump(2) << std::endl;
  else
    std::cout << "compare: " << prefix << "{tcv,tic,axial,coronal,sagittal,ellipsoids,change}.png; TCV " << report["frame_ms"]["tcv"]["idle"].get<double>()
              << " ms (dragging " << report["frame_ms"]["tcv"]["dragging"].get<double>() << " ms), TIC "
              << report["frame_ms"]["tic"]["idle"].get<double>() << " ms (dragging " << report["frame_ms"]["tic"]["dragging"].get<double>()
              << " ms), change closeup " << report["frame_ms"]["change"]["idle"].get<double>() << " ms (dragging "
              << report["frame_ms"]["change"]["dragging"].get<double>() << " ms)\n"
              << "change of " << changeMaskName(surface->mask) << " from time point 1 to 2: growth " << surface->change.growthVoxels
              << " voxels, shrinkage " << surface->change.shrinkVoxels << " voxels, median " << surface->change.medianMm << " mm, max "
              << surface->change.maxMm << " mm\n";
  return 0;
}

} // namespace

void addCompareCommand(CommandTable& table) {
  table.add(table.top(), "compare",
            "the TumorComparison views without a display: TCV, TIC, axial, coronal, sagittal, ellipsoid diagram and change "
            "closeup PNGs, the regions and the surface change",
            declare, run);
}

} // namespace tv::cli
