// tumorvis skeleton MASK -o SKELETON.nii.gz [--json]
// tumorvis change --before MASK1 --after MASK2 [-o VECTORS.json] [--json]
// tumorvis change --study DIR --region T1|T2|PET [--transforms DIR] [-o VECTORS.json] [--json]
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "Tumor/Components.h"
#include "Tumor/CurveSkeleton.h"
#include "Tumor/StudyTumorIndex.h"
#include "Tumor/SurfaceChange.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace tv::cli {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t countSet(const ImageU8& m) {
  std::size_t n = 0;
  for (auto v : m.voxels) n += v != 0;
  return n;
}

nlohmann::json vec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

} // namespace

int runSkeleton(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"-o"}, {"--json"});
  if (args.positional().size() != 1 || !args.value("-o")) throw UsageError{"skeleton takes MASK -o SKELETON.nii.gz"};
  checkOutputFile(*args.value("-o"));
  const ImageU8 mask = readNiftiMask(args.positional()[0]);
  const auto start = std::chrono::steady_clock::now();
  const ImageU8 skeleton = curveSkeleton(mask);
  const double seconds = secondsSince(start);
  const std::size_t components = connectedComponents(skeleton).size();
  // The file is the last step: nothing that can fail comes after it.
  writeNifti(skeleton, *args.value("-o"));
  const nlohmann::json j = {{"mask_voxels", countSet(mask)}, {"skeleton_voxels", countSet(skeleton)},
                            {"components", components}, {"seconds", seconds}};
  if (args.flag("--json")) std::cout << j.dump(2) << std::endl;
  else std::printf("skeleton: %zu of %zu voxels, %zu components, %.3f s\n", countSet(skeleton), countSet(mask), components, seconds);
  return 0;
}

int runChange(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--before", "--after", "--study", "--region", "--transforms", "-o"}, {"--json"});
  if (auto out = args.value("-o")) checkOutputFile(*out);
  TerminalProgress progress;
  ImageU8 before, after;
  if (auto study = args.value("--study")) {
    const std::string region = args.value("--region").value_or("");
    int kind = -1;
    for (int k = 0; k < 3; ++k)
      if (region == seriesKindName(k)) kind = k;
    if (kind < 0) throw UsageError{"change --study needs --region T1, T2 or PET"};
    StudyTumorIndexOptions options;
    options.transformsFolder = args.value("--transforms").value_or("");
    const StudyTumorIndex index = buildStudyTumorIndex(readStudyManifest(*study), options, progress);
    before = after = ImageU8(index.index.geometry, 0);
    for (std::size_t n = 0; n < index.index.voxels.size(); ++n) {
      before.voxels[n] = (index.index.voxels[n] >> tumorIndexBit(kind, 0)) & 1;
      after.voxels[n] = (index.index.voxels[n] >> tumorIndexBit(kind, 1)) & 1;
    }
  } else {
    const auto b = args.value("--before"), a = args.value("--after");
    if (!b || !a) throw UsageError{"change needs --before M1 --after M2, or --study DIR --region NAME"};
    before = readNiftiMask(*b);
    after = readNiftiMask(*a);
    if (!before.geometry.sameGrid(after.geometry, 1e-4)) throw InputError(*a, "not on the grid of " + *b);
  }
  const auto start = std::chrono::steady_clock::now();
  const SurfaceChange change = computeSurfaceChange(before, after);
  const double seconds = secondsSince(start);
  if (auto out = args.value("-o")) {
    nlohmann::json vectors = nlohmann::json::array();
    for (const auto& v : change.vectors)
      vectors.push_back({{"position", vec3(v.position)}, {"direction", vec3(v.direction)}, {"length_mm", v.lengthMm},
                         {"kind", v.growth ? "growth" : "shrinkage"}});
    PendingFile pending(*out);
    {
      std::ofstream file(pending.temporaryPath());
      file << nlohmann::json{{"vectors", vectors}}.dump() << "\n";
      if (!file) throw InputError(*out, "cannot write");
    }
    pending.commit();
  }
  const nlohmann::json summary = {{"growth_voxels", change.growthVoxels}, {"shrink_voxels", change.shrinkVoxels},
                                  {"median_mm", change.medianMm},        {"max_mm", change.maxMm},
                                  {"vectors", change.vectors.size()},     {"skeleton_points", change.skeletonPoints},
                                  {"seconds", seconds},                   {"message", change.message}};
  if (args.flag("--json")) {
    std::cout << summary.dump(2) << std::endl;
  } else {
    std::printf("growth %zu voxels, shrinkage %zu voxels, change median %.2f mm, max %.2f mm (%zu skeleton points, %.3f s)\n",
                change.growthVoxels, change.shrinkVoxels, change.medianMm, change.maxMm, change.skeletonPoints, seconds);
    if (!change.message.empty()) std::printf("note: %s\n", change.message.c_str());
  }
  return 0;
}

} // namespace tv::cli
