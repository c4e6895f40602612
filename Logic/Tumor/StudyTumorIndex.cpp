#include "Tumor/StudyTumorIndex.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace tv {

StudyTumorIndex buildStudyTumorIndex(const StudyManifest& study, const StudyTumorIndexOptions& options,
                                     ProgressReporter& progress) {
  StudyTumorIndex out;
  const StudySeriesEntry& referenceEntry = study.timePoints[0].series[SeriesT1];
  const VolumeListing referenceListing = describeVolumes(referenceEntry.folder, progress);
  out.reference = referenceListing.volumes.at(0).geometry;
  ImageF reference; // loaded only when something must be registered

  std::array<std::optional<TumorIndexMask>, kTumorIndexBits> masks;
  for (int tp = 0; tp < 2; ++tp)
    for (int kind = 0; kind < 3; ++kind) {
      const int bit = tumorIndexBit(kind, tp);
      const StudySeriesEntry& entry = study.timePoints[std::size_t(tp)].series[std::size_t(kind)];
      if (!entry.present()) continue; // an absent series leaves its bit empty (identity transform)
      out.present[std::size_t(bit)] = true;
      const VolumeListing listing = describeVolumes(entry.folder, progress);
      if (listing.volumes.size() != 1) throw InputError(entry.folder, "expected one series in the folder");
      RigidTransform& transform = out.referenceToSeries[std::size_t(bit)];
      if (bit == 0) {
        transform = RigidTransform{};
      } else if (!options.transformsFolder.empty()) {
        transform = readItkTransform((fs::path(options.transformsFolder) / (study.timePoints[std::size_t(tp)].name + "_" +
                                                                             seriesKindName(kind) + "_from_reference.tfm"))
                                         .string());
      } else {
        if (reference.empty()) reference = loadVolume(referenceListing, "", progress);
        RigidRegistrationSettings settings = options.registration;
        if (kind == SeriesPet) settings.fixedResolutionMatchingMm = options.petResolutionMatchingMm;
        out.registrations[std::size_t(bit)] = registerRigid(reference, loadVolume(listing, "", progress), settings, progress);
        transform = out.registrations[std::size_t(bit)].fixedToMoving;
      }
      if (entry.mask.empty()) continue;
      ImageU8 mask = readNiftiMask(entry.mask);
      checkMaskMatchesImage(mask.geometry, listing.volumes[0].geometry, entry.mask);
      masks[std::size_t(bit)] = TumorIndexMask{std::move(mask), transform};
    }
  out.index = buildTumorIndex(out.reference, masks);
  return out;
}

namespace {
std::string transformFile(const StudyManifest& study, int tp, int kind, const std::string& folder) {
  return (std::filesystem::path(folder) / (study.timePoints[std::size_t(tp)].name + "_" + seriesKindName(kind) + "_from_reference.tfm"))
      .string();
}
} // namespace

void writeStudyTransforms(const StudyManifest& study, const StudyTumorIndex& index, const std::string& folder) {
  std::filesystem::create_directories(folder);
  for (int tp = 0; tp < 2; ++tp)
    for (int kind = 0; kind < 3; ++kind)
      if (study.timePoints[std::size_t(tp)].series[std::size_t(kind)].present())
        writeItkTransform(index.referenceToSeries[std::size_t(tumorIndexBit(kind, tp))], transformFile(study, tp, kind, folder));
}

bool hasStudyTransforms(const StudyManifest& study, const std::string& folder) {
  if (folder.empty()) return false;
  for (int tp = 0; tp < 2; ++tp)
    for (int kind = 0; kind < 3; ++kind)
      if (study.timePoints[std::size_t(tp)].series[std::size_t(kind)].present() &&
          !std::filesystem::exists(transformFile(study, tp, kind, folder)))
        return false;
  return true;
}

} // namespace tv
