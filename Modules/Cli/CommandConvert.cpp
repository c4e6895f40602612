// tumorvis convert: one series to NIfTI. `tumorvis convert --help` lists the options (declared below).
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <cstdio>
#include <optional>

namespace tv::cli {

namespace {

int warnAbout(const VolumeListing& listing) {
  for (const auto& v : listing.volumes)
    for (const auto& w : v.warnings) std::fprintf(stderr, "warning: %s: %s\n", v.source.c_str(), w.c_str());
  return 0;
}

struct ConvertOptions {
  std::string path, output, series;
  bool suv = false;
};

void declare(CLI::App& command, ConvertOptions& o) {
  addPositional(command, "PATH", o.path, "a DICOM file or folder, or a NIfTI file");
  addText(command, "--series", "UID", o.series, "the series to convert (default: the only or first one)");
  addFlag(command, "--suv", o.suv, "PET as body-weight SUV (float); refused with the reason when the tags do not allow it");
  addText(command, "-o", "OUT.nii[.gz]", o.output, "the NIfTI file (written atomically)")->required();
}

int run(const ConvertOptions& o) {
  if (!isNiftiPath(o.output)) throw InputError(o.output, "output must end in .nii or .nii.gz");
  checkOutputFile(o.output);
  TerminalProgress progress;
  const VolumeListing listing = describeVolumes(o.path, progress);
  const std::string uid = o.series;
  // Most series are int16 through and through: no float volume, no second copy to write.
  std::optional<VoxelBuffer<std::int16_t>> compact;
  if (!o.suv) compact = loadVoxelsInt16(listing, uid, progress);
  if (compact) {
    writeNifti(*compact, o.output, progress);
    return warnAbout(listing);
  }
  ImageF image = loadVolume(listing, uid, progress);
  if (o.suv) {
    const VolumeDescription* chosen = &listing.volumes.front();
    for (const auto& v : listing.volumes)
      if (v.uid == uid) chosen = &v;
    if (!chosen->suv) throw InputError(chosen->source, "--suv: not a PET series");
    if (!chosen->suv->available) throw InputError(chosen->source, "--suv: SUV not available: " + chosen->suv->reason);
    for (float& v : image.voxels) v = float(double(v) * chosen->suv->factor);
  }
  NiftiWriteOptions options;
  options.compactIntegers = !o.suv; // SUV values are fractional: keep float
  writeNifti(image, o.output, options, progress);
  return warnAbout(listing);
}

} // namespace

void addConvertCommand(CommandTable& table) {
  table.add(table.top(), "convert", "one series to NIfTI; integer data stays int16", declare, run);
}

} // namespace tv::cli
