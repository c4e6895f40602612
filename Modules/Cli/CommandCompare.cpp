// tumorvis compare --study DIR [--transforms DIR] [--size N] [--timepoint 1|2] [--lens X,Y,Z,R]
//                  [--change-region T1|T2|PET] [--change-arrows] [--change-skeleton] [--change-height-map FACTOR]
//                  -o PREFIX [--json]
// The TumorComparison views without a display: what the workstation shows, as files.
#include "Arguments.h"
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

int runCompare(int argc, char** argv) {
  Arguments args(argc, argv, 2,
                 {"--study", "--transforms", "--size", "--timepoint", "--lens", "--repeat", "--change-region", "--change-height-map", "-o"},
                 {"--json", "--change-arrows", "--change-skeleton"});
  const auto study = args.value("--study");
  const auto prefix = args.value("-o");
  if (!study || !prefix) throw UsageError{"compare needs --study DIR and -o PREFIX"};
  for (const char* name : {"tcv", "tic", "axial", "coronal", "sagittal", "ellipsoids", "change"}) checkOutputFile(*prefix + name + ".png");
  // Every option is checked before the study is loaded.
  const ImageSize size = args.value("--size") ? parseSize(*args.value("--size"), "--size", 16, 4096, true) : ImageSize{384, 384};
  const int width = size.width, height = size.height;
  const int repeat = int(args.integer("--repeat", 1, 1, 100));
  const int timePoint = int(args.integer("--timepoint", 0, 1, 2));
  std::optional<std::vector<double>> lens;
  if (auto text = args.value("--lens")) {
    lens = parseNumbers(*text, 4, "--lens", -1e5, 1e5);
    LinkedState::checkLensRadius((*lens)[3], "--lens radius"); // the one lens rule (GUI, CLI, Python)
  }
  int changeMask = 0; // 0: the mask that changed most
  if (auto region = args.value("--change-region")) {
    for (int mask : {1, 2, 4})
      if (*region == changeMaskName(mask)) changeMask = mask;
    if (!changeMask) throw UsageError{"--change-region takes T1, T2 or PET, not '" + *region + "'"};
  }
  const double heightMap = args.number("--change-height-map", 0, 0.1, 20); // 0: off
  TerminalProgress progress;
  TumorComparison module;
  module.loadStudy(*study, args.value("--transforms").value_or(""), progress);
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
  module.setChangeOptions(args.flag("--change-arrows"), heightMap > 0, heightMap > 0 ? heightMap : module.state().changeExaggeration,
                          args.flag("--change-skeleton"));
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
  writePng(changeCloseupImage(change), *prefix + "change.png");
  writePng({width, height, toSrgb8(tcv)}, *prefix + "tcv.png");
  writePng({width, height, toSrgb8(tic.image)}, *prefix + "tic.png");
  // The ellipsoid diagram is CPU-rendered: no X server or DISPLAY needed.
  RenderResult ellipsoids;
  report["frame_ms"]["ellipsoids"]["idle"] = median([&] { ellipsoids = module.renderEllipsoidDiagram(width, height, progress); });
  writePng({width, height, toSrgb8(ellipsoids)}, *prefix + "ellipsoids.png");
  const char* names[3] = {"sagittal", "coronal", "axial"};
  // Along the patient axes, radiological, annotated (letters, position, scale bar).
  for (int a = 0; a < 3; ++a) writePng(module.renderSlice(SliceAxis(a), true).image, *prefix + names[a] + ".png");
  const TimePointOverlap& s = module.statistics().timePoints[std::size_t(module.state().timePoint)];
  for (int code = 1; code < 8; ++code)
    report["regions"][overlapRegionName(code)] = {{"voxels", s.regions[std::size_t(code)].voxels}, {"ml", s.regions[std::size_t(code)].ml}};
  const glm::dvec3 c = module.state().lensCentre;
  report["lens"] = {{"centre", {c.x, c.y, c.z}}, {"radius_mm", module.state().lensRadiusMm}};
  if (args.flag("--json")) std::cout << report.dump(2) << std::endl;
  else
    std::cout << "compare: " << *prefix << "{tcv,tic,axial,coronal,sagittal,ellipsoids,change}.png; TCV " << report["frame_ms"]["tcv"]["idle"].get<double>()
              << " ms (dragging " << report["frame_ms"]["tcv"]["dragging"].get<double>() << " ms), TIC "
              << report["frame_ms"]["tic"]["idle"].get<double>() << " ms (dragging " << report["frame_ms"]["tic"]["dragging"].get<double>()
              << " ms), change closeup " << report["frame_ms"]["change"]["idle"].get<double>() << " ms (dragging "
              << report["frame_ms"]["change"]["dragging"].get<double>() << " ms)\n"
              << "change of " << changeMaskName(surface->mask) << " from time point 1 to 2: growth " << surface->change.growthVoxels
              << " voxels, shrinkage " << surface->change.shrinkVoxels << " voxels, median " << surface->change.medianMm << " mm, max "
              << surface->change.maxMm << " mm\n";
  return 0;
}

} // namespace tv::cli
