// tumorvis index: the tumor index of a study folder (--study) or of explicit masks on a reference
// grid (--reference). `tumorvis index --help` lists the options (declared below).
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
const char* kMaskMeanings[kTumorIndexBits] = {"T1 mask", "T2 mask", "PET mask", "T1 mask at time point 2",
                                              "T2 mask at time point 2", "PET mask at time point 2"};

struct IndexOptions {
  std::string output, transforms;
  std::optional<std::string> study, transformsOut, reference;
  std::array<std::optional<std::string>, kTumorIndexBits> masks, maskTransforms; ///< in bit order
};

void declare(CLI::App& command, IndexOptions& o) {
  addText(command, "--study", "DIR", o.study, "a study folder: every series registered to the baseline T1");
  addText(command, "--transforms", "DIR", o.transforms, "with --study: its *_from_reference.tfm files instead of registering");
  addText(command, "--transforms-out", "DIR", o.transformsOut, "with --study: write the transforms used");
  addText(command, "--reference", "REF", o.reference, "instead of --study: the reference grid (NIfTI or DICOM series)");
  for (int bit = 0; bit < kTumorIndexBits; ++bit)
    addText(command, kMaskOptions[bit], "M", o.masks[std::size_t(bit)], std::string("with --reference: the ") + kMaskMeanings[bit]);
  for (int bit = 0; bit < kTumorIndexBits; ++bit)
    addText(command, std::string("--transform-") + (kMaskOptions[bit] + 2), "T.tfm", o.maskTransforms[std::size_t(bit)],
            std::string("maps reference points into the ") + kMaskMeanings[bit] + " (without it the mask lies on the reference grid)");
  addText(command, "-o", "INDEX.nii.gz", o.output, "the tumor index")->required();
}

int run(const IndexOptions& o) {
  const std::string& output = o.output;
  if (!isNiftiPath(output)) throw InputError(output, "output must end in .nii or .nii.gz");
  checkOutputFile(output);
  TerminalProgress progress;

  if (auto study = o.study) {
    StudyTumorIndexOptions options;
    options.transformsFolder = o.transforms;
    const StudyManifest manifest = readStudyManifest(*study);
    const StudyTumorIndex result = buildStudyTumorIndex(manifest, options, progress);
    if (auto out = o.transformsOut) writeStudyTransforms(manifest, result, *out);
    for (int bit = 1; bit < kTumorIndexBits; ++bit)
      if (!result.registrations[std::size_t(bit)].log.empty())
        std::fprintf(stderr, "registered %s: metric %.4f, %u iterations, %.1f s\n", kMaskOptions[bit] + 2,
                     result.registrations[std::size_t(bit)].metricValue, result.registrations[std::size_t(bit)].iterations,
                     result.registrations[std::size_t(bit)].seconds);
    for (int bit = 0; bit < kTumorIndexBits; ++bit)
      if (!result.present[std::size_t(bit)])
        std::fprintf(stderr, "no %s series in the study: bit %d of the index stays empty\n", kMaskOptions[bit] + 2, bit);
    writeNifti(result.index, output);
    return 0;
  }

  const auto referencePath = o.reference;
  if (!referencePath) throw UsageError{"index needs --study DIR or --reference REF with masks"};
  const Geometry reference = describeVolumes(*referencePath, progress).volumes.at(0).geometry;
  std::array<std::optional<TumorIndexMask>, kTumorIndexBits> masks;
  bool any = false;
  for (int bit = 0; bit < kTumorIndexBits; ++bit) {
    const auto path = o.masks[std::size_t(bit)];
    if (!path) continue;
    any = true;
    TumorIndexMask m{readNiftiMask(*path), RigidTransform{}};
    if (auto t = o.maskTransforms[std::size_t(bit)]) {
      m.referenceToMask = readItkTransform(*t);
    } else {
      // Without a transform the mask must already lie on the reference grid.
      checkMaskMatchesImage(m.mask.geometry, reference, *path);
    }
    masks[std::size_t(bit)] = std::move(m);
  }
  if (!any) throw UsageError{"index needs at least one mask (--t1, --t2, --pet, --t1-2, --t2-2, --pet-2)"};
  writeNifti(buildTumorIndex(reference, masks), output);
  return 0;
}

} // namespace

void addIndexCommand(CommandTable& table) {
  table.add(table.top(), "index",
            "the tumor index (bits: T1, T2, PET at time point 1, the same at 2) of a study folder (--study), or of explicit "
            "masks on a reference grid (--reference)",
            declare, run);
}

} // namespace tv::cli
