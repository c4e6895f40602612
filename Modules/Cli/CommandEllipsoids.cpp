// tumorvis ellipsoids: `tumorvis ellipsoids --help` lists the options (declared below).
//   A file whose voxels are all 0 or 1 is a mask; otherwise a tumor index, whose regions
//   are the masks ("T1", "T2", "PET", "T1-2", "T2-2", "PET-2") and the exclusive overlap
//   regions with more than one mask ("T1+T2", "T1+PET", "T2+PET", "T1+T2+PET", and the
//   same with "-2" for time point 2). Without --region: every non-empty one.
#include "Commands.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"
#include "Tumor/Components.h"
#include "Tumor/IndexRegions.h"
#include "Tumor/MinimumVolumeEllipsoid.h"
#include "Tumor/OverlapStatistics.h"

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

struct EllipsoidsOptions {
  std::string path;
  std::optional<std::string> region;
  double tolerance = MveeSettings{}.tolerance;
  bool noAwaySteps = false, json = false;
};

std::vector<std::string> regionNames() {
  std::vector<std::string> names;
  for (const IndexRegion& region : indexRegions()) names.push_back(region.name);
  return names;
}

void declare(CLI::App& command, EllipsoidsOptions& o) {
  addPositional(command, "MASK_OR_INDEX", o.path, "a 0/1 mask or a tumor index (NIfTI)");
  addChoice(command, "--region", "NAME", o.region, regionNames(), "one region of an index (default: every non-empty one)");
  addNumber(command, "--tolerance", "T", o.tolerance, 1e-12, 1, "Khachiyan's convergence tolerance");
  addFlag(command, "--no-away-steps", o.noAwaySteps, "plain Khachiyan iterations, without Todd-Yildirim away steps");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int run(const EllipsoidsOptions& o) {
  MveeSettings settings;
  settings.tolerance = o.tolerance;
  const ImageU8 image = readNiftiMask(o.path);
  settings.awaySteps = !o.noAwaySteps;
  const bool isMask = std::all_of(image.voxels.begin(), image.voxels.end(), [](std::uint8_t v) { return v <= 1; });
  std::vector<IndexRegion> regions =
      isMask ? std::vector<IndexRegion>{{"mask", [](std::uint8_t v) { return v != 0; }}} : indexRegions();
  if (const auto& wanted = o.region; wanted && !isMask) {
    regions = {indexRegion(*wanted)};
  }
  // Every region and component is found inside the bounding box of the set voxels (a few
  // percent of a head volume; positions keep their world coordinates through the crop's
  // geometry), then the ellipsoids of all components are fitted in parallel, kept in order.
  const VoxelBox box = boundingBox(image, 0);
  struct Job {
    const IndexRegion* region;
    Component component;
    Ellipsoid ellipsoid;
    std::string error;
  };
  std::vector<Job> jobs;
  if (!box.empty()) {
    const ImageU8 part = crop(image, box);
    for (const IndexRegion& region : regions)
      for (Component& c : connectedComponents(regionMask(part, region))) jobs.push_back({&region, std::move(c), {}, {}});
    tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t n) {
      try {
        jobs[n].ellipsoid = componentEllipsoid(jobs[n].component.voxels, part.geometry, settings);
      } catch (const InputError& error) {
        jobs[n].error = error.what();
      }
    });
  }
  nlohmann::json components = nlohmann::json::array();
  for (const Job& job : jobs) {
    if (!job.error.empty()) // e.g. qhull's: say which file, region and component
      throw InputError(o.path, "region " + job.region->name + ", component of " +
                                                 std::to_string(job.component.voxels.size()) + " voxels: " + job.error);
    const Ellipsoid& e = job.ellipsoid;
    nlohmann::json axes = nlohmann::json::array();
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) axes.push_back(e.axes[k][a]);
    components.push_back({{"region", job.region->name},
                          {"voxels", job.component.voxels.size()},
                          {"center", {e.center.x, e.center.y, e.center.z}},
                          {"radii", {e.radii.x, e.radii.y, e.radii.z}},
                          {"axes", axes},
                          {"volume_mm3", e.volumeMm3},
                          {"iterations", e.iterations},
                          {"converged", e.converged}});
  }
  if (o.json) {
    std::cout << nlohmann::json{{"components", components}}.dump(2) << std::endl;
  } else {
    std::printf("%-12s %8s %28s %26s %12s %6s\n", "region", "voxels", "center (LPS mm)", "radii (mm)", "volume mm3", "iter");
    for (const auto& c : components)
      std::printf("%-12s %8zu %8.2f %8.2f %8.2f   %7.2f %7.2f %7.2f %12.1f %6d\n", c["region"].get<std::string>().c_str(),
                  c["voxels"].get<std::size_t>(), c["center"][0].get<double>(), c["center"][1].get<double>(),
                  c["center"][2].get<double>(), c["radii"][0].get<double>(), c["radii"][1].get<double>(),
                  c["radii"][2].get<double>(), c["volume_mm3"].get<double>(), c["iterations"].get<int>());
  }
  return 0;
}

} // namespace

void addEllipsoidsCommand(CommandTable& table) {
  table.add(table.top(), "ellipsoids",
            "26-connected components and the minimum-volume ellipsoid enclosing each component's voxels", declare, run);
}

} // namespace tv::cli
