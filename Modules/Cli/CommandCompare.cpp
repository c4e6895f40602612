// tumorvis compare --study DIR [--transforms DIR] [--size N] [--timepoint 1|2] [--lens X,Y,Z,R] -o PREFIX [--json]
// The TumorComparison views without a display: what the workstation shows, as files.
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Comparison/TumorComparison.h"
#include "Rendering/VolumeRenderer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace tv::cli {

int runCompare(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--study", "--transforms", "--size", "--timepoint", "--lens", "-o"}, {"--json"});
  const auto study = args.value("--study");
  const auto prefix = args.value("-o");
  if (!study || !prefix) throw UsageError{"compare needs --study DIR and -o PREFIX"};
  const int size = args.value("--size") ? int(parseNumber(*args.value("--size"), "--size")) : 384;
  if (size < 16 || size > 4096) throw UsageError{"--size takes 16..4096"};
  TerminalProgress progress;
  TumorComparison module;
  module.loadStudy(*study, args.value("--transforms").value_or(""), progress);
  if (auto tp = args.value("--timepoint")) {
    const int t = int(parseNumber(*tp, "--timepoint"));
    if (t != 1 && t != 2) throw UsageError{"--timepoint takes 1 or 2"};
    module.state().timePoint = t - 1;
    module.setLens(module.unionCentre(), module.state().lensRadiusMm);
  }
  if (auto lens = args.value("--lens")) {
    const std::vector<double> v = parseNumbers(*lens, 4, "--lens");
    module.setLens(glm::dvec3(v[0], v[1], v[2]), v[3]);
  }
  nlohmann::json report;
  auto timed = [&](const char* name, auto&& render) {
    const auto start = std::chrono::steady_clock::now();
    render();
    report["frame_ms"][name] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  timed("tcv", [&] { writePng({size, size, toSrgb8(module.renderContextView(size, size, 0, progress))}, *prefix + "tcv.png"); });
  timed("tic", [&] { writePng({size, size, toSrgb8(module.renderCloseup(size, size, 0, progress).image)}, *prefix + "tic.png"); });
  const char* names[3] = {"sagittal", "coronal", "axial"};
  for (int a = 0; a < 3; ++a) writePng(module.renderSlice(SliceAxis(a)), *prefix + names[a] + ".png");
  const TimePointOverlap& s = module.statistics().timePoints[std::size_t(module.state().timePoint)];
  for (int code = 1; code < 8; ++code)
    report["regions"][overlapRegionName(code)] = {{"voxels", s.regions[std::size_t(code)].voxels}, {"ml", s.regions[std::size_t(code)].ml}};
  const glm::dvec3 c = module.state().lensCentre;
  report["lens"] = {{"centre", {c.x, c.y, c.z}}, {"radius_mm", module.state().lensRadiusMm}};
  if (args.flag("--json")) std::cout << report.dump(2) << std::endl;
  else
    std::cout << "compare: " << *prefix << "{tcv,tic,axial,coronal,sagittal}.png; TCV " << report["frame_ms"]["tcv"].get<double>()
              << " ms, TIC " << report["frame_ms"]["tic"].get<double>() << " ms\n";
  return 0;
}

} // namespace tv::cli
