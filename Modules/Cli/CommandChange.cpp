// tumorvis skeleton, tumorvis change (--before/--after masks, or --study DIR --region MASK):
// `tumorvis skeleton --help` and `tumorvis change --help` list the options (declared below).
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

struct SkeletonOptions {
  std::string mask, output;
  bool json = false;
};

void declareSkeleton(CLI::App& command, SkeletonOptions& o) {
  addPositional(command, "MASK", o.mask, "a 0/1 mask (NIfTI)");
  addText(command, "-o", "SKELETON.nii.gz", o.output, "the skeleton as a 0/1 mask")->required();
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runSkeleton(const SkeletonOptions& o) {
  checkOutputFile(o.output);
  const ImageU8 mask = readNiftiMask(o.mask);
  const auto start = std::chrono::steady_clock::now();
  const ImageU8 skeleton = curveSkeleton(mask);
  const double seconds = secondsSince(start);
  const std::size_t components = connectedComponents(skeleton).size();
  // The file is the last step: nothing that can fail comes after it.
  writeNifti(skeleton, o.output);
  const nlohmann::json j = {{"mask_voxels", countSet(mask)}, {"skeleton_voxels", countSet(skeleton)},
                            {"components", components}, {"seconds", seconds}};
  if (o.json) std::cout << j.dump(2) << std::endl;
  else std::printf("skeleton: %zu of %zu voxels, %zu components, %.3f s\n", countSet(skeleton), countSet(mask), components, seconds);
  return 0;
}

struct ChangeOptions {
  std::optional<std::string> before, after, study, output;
  std::optional<int> kind; ///< --region: SeriesT1, SeriesT2 or SeriesPet
  std::string transforms;
  bool json = false;
};

void declareChange(CLI::App& command, ChangeOptions& o) {
  std::vector<std::pair<std::string, int>> kinds;
  for (int k = 0; k < 3; ++k) kinds.emplace_back(seriesKindName(k), k);
  addText(command, "--before", "M1", o.before, "the mask at time point 1");
  addText(command, "--after", "M2", o.after, "the mask at time point 2, on the grid of M1");
  addText(command, "--study", "DIR", o.study, "instead: the masks from the study's tumor index (needs --region)");
  addChoice(command, "--region", "MASK", o.kind, kinds, "the study's mask");
  addText(command, "--transforms", "DIR", o.transforms, "the study's *_from_reference.tfm files instead of registering");
  addText(command, "-o", "VECTORS.json", o.output, "the change vectors");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int runChange(const ChangeOptions& o) {
  if (auto out = o.output) checkOutputFile(*out);
  TerminalProgress progress;
  ImageU8 before, after;
  if (auto study = o.study) {
    if (!o.kind) throw UsageError{"change --study needs --region T1, T2 or PET"};
    const int kind = *o.kind;
    StudyTumorIndexOptions options;
    options.transformsFolder = o.transforms;
    const StudyTumorIndex index = buildStudyTumorIndex(readStudyManifest(*study), options, progress);
    before = after = ImageU8(index.index.geometry, 0);
    for (std::size_t n = 0; n < index.index.voxels.size(); ++n) {
      before.voxels[n] = (index.index.voxels[n] >> tumorIndexBit(kind, 0)) & 1;
      after.voxels[n] = (index.index.voxels[n] >> tumorIndexBit(kind, 1)) & 1;
    }
  } else {
    const auto b = o.before, a = o.after;
    if (!b || !a) throw UsageError{"change needs --before M1 --after M2, or --study DIR --region NAME"};
    before = readNiftiMask(*b);
    after = readNiftiMask(*a);
    if (!before.geometry.sameGrid(after.geometry, 1e-4)) throw InputError(*a, "not on the grid of " + *b);
  }
  const auto start = std::chrono::steady_clock::now();
  const SurfaceChange change = computeSurfaceChange(before, after);
  const double seconds = secondsSince(start);
  if (auto out = o.output) {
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
  if (o.json) {
    std::cout << summary.dump(2) << std::endl;
  } else {
    std::printf("growth %zu voxels, shrinkage %zu voxels, change median %.2f mm, max %.2f mm (%zu skeleton points, %.3f s)\n",
                change.growthVoxels, change.shrinkVoxels, change.medianMm, change.maxMm, change.skeletonPoints, seconds);
    if (!change.message.empty()) std::printf("note: %s\n", change.message.c_str());
  }
  return 0;
}

} // namespace

void addSkeletonCommand(CommandTable& table) {
  table.add(table.top(), "skeleton",
            "curve skeleton by topology-preserving thinning (one component per component, loops kept, short branches pruned)",
            declareSkeleton, runSkeleton);
}

void addChangeCommand(CommandTable& table) {
  table.add(table.top(), "change",
            "surface change of one mask between time points (--before M1 --after M2, or --study DIR --region MASK): growth, "
            "shrinkage, change vectors",
            declareChange, runChange);
}

} // namespace tv::cli
