// tumorvis index --reference REF --t1 M --t2 M --pet M [--t1-2 M --t2-2 M --pet-2 M]
//                [--transform-t1 T.tfm ...] -o INDEX.nii.gz
// tumorvis index --study DIR [--transforms DIR] [--transforms-out DIR] -o INDEX.nii.gz
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Tumor/StudyTumorIndex.h"
#include "Tumor/TumorIndex.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace tv::cli {

namespace {
const char* kMaskOptions[kTumorIndexBits] = {"--t1", "--t2", "--pet", "--t1-2", "--t2-2", "--pet-2"};
}

int runIndex(int argc, char** argv) {
  std::set<std::string> valued = {"-o", "--reference", "--study", "--transforms", "--transforms-out"};
  for (const char* m : kMaskOptions) {
    valued.insert(m);
    valued.insert(std::string("--transform-") + (m + 2));
  }
  Arguments args(argc, argv, 2, valued, {});
  const auto output = args.value("-o");
  if (!output) throw UsageError{"index needs -o INDEX.nii.gz"};
  if (!isNiftiPath(*output)) throw InputError(*output, "output must end in .nii or .nii.gz");
  checkOutputFile(*output);
  TerminalProgress progress;

  if (auto study = args.value("--study")) {
    StudyTumorIndexOptions options;
    options.transformsFolder = args.value("--transforms").value_or("");
    const StudyManifest manifest = readStudyManifest(*study);
    const StudyTumorIndex result = buildStudyTumorIndex(manifest, options, progress);
    if (auto out = args.value("--transforms-out")) writeStudyTransforms(manifest, result, *out);
    for (int bit = 1; bit < kTumorIndexBits; ++bit)
      if (!result.registrations[std::size_t(bit)].log.empty())
        std::fprintf(stderr, "registered %s: metric %.4f, %u iterations, %.1f s\n", kMaskOptions[bit] + 2,
                     result.registrations[std::size_t(bit)].metricValue, result.registrations[std::size_t(bit)].iterations,
                     result.registrations[std::size_t(bit)].seconds);
    for (int bit = 0; bit < kTumorIndexBits; ++bit)
      if (!result.present[std::size_t(bit)])
        std::fprintf(stderr, "no %s series in the study: bit %d of the index stays empty\n", kMaskOptions[bit] + 2, bit);
    writeNifti(result.index, *output);
    return 0;
  }

  const auto referencePath = args.value("--reference");
  if (!referencePath) throw UsageError{"index needs --study DIR or --reference REF with masks"};
  const Geometry reference = describeVolumes(*referencePath, progress).volumes.at(0).geometry;
  std::array<std::optional<TumorIndexMask>, kTumorIndexBits> masks;
  bool any = false;
  for (int bit = 0; bit < kTumorIndexBits; ++bit) {
    const auto path = args.value(kMaskOptions[bit]);
    if (!path) continue;
    any = true;
    TumorIndexMask m{readNiftiMask(*path), RigidTransform{}};
    if (auto t = args.value(std::string("--transform-") + (kMaskOptions[bit] + 2))) {
      m.referenceToMask = readItkTransform(*t);
    } else {
      // Without a transform the mask must already lie on the reference grid.
      checkMaskMatchesImage(m.mask.geometry, reference, *path);
    }
    masks[std::size_t(bit)] = std::move(m);
  }
  if (!any) throw UsageError{"index needs at least one mask (--t1, --t2, --pet, --t1-2, --t2-2, --pet-2)"};
  writeNifti(buildTumorIndex(reference, masks), *output);
  return 0;
}

} // namespace tv::cli
