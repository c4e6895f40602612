// tumorvis convert PATH [--series UID] [--suv] -o OUT.nii.gz
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"

#include <cstdio>

namespace tv::cli {

namespace {
int warnAbout(const VolumeListing& listing) {
  for (const auto& v : listing.volumes)
    for (const auto& w : v.warnings) std::fprintf(stderr, "warning: %s: %s\n", v.source.c_str(), w.c_str());
  return 0;
}
} // namespace

int runConvert(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"-o", "--series"}, {"--suv"});
  if (args.positional().size() != 1) throw UsageError{"convert takes one PATH (a DICOM file or folder, or NIfTI)"};
  const auto output = args.value("-o");
  if (!output) throw UsageError{"convert needs -o OUT.nii.gz"};
  if (!isNiftiPath(*output)) throw InputError(*output, "output must end in .nii or .nii.gz");
  checkOutputFile(*output);
  TerminalProgress progress;
  const VolumeListing listing = describeVolumes(args.positional()[0], progress);
  const std::string uid = args.value("--series").value_or("");
  // Most series are int16 through and through: no float volume, no second copy to write.
  std::optional<ImageS16> compact;
  if (!args.flag("--suv")) compact = loadVolumeInt16(listing, uid, progress);
  if (compact) {
    writeNifti(*compact, *output, progress);
    return warnAbout(listing);
  }
  ImageF image = loadVolume(listing, uid, progress);
  if (args.flag("--suv")) {
    const VolumeDescription* chosen = &listing.volumes.front();
    for (const auto& v : listing.volumes)
      if (v.uid == uid) chosen = &v;
    if (!chosen->suv) throw InputError(chosen->source, "--suv: not a PET series");
    if (!chosen->suv->available) throw InputError(chosen->source, "--suv: SUV not available: " + chosen->suv->reason);
    for (float& v : image.voxels) v = float(double(v) * chosen->suv->factor);
  }
  NiftiWriteOptions options;
  options.compactIntegers = !args.flag("--suv"); // SUV values are fractional: keep float
  writeNifti(image, *output, options, progress);
  return warnAbout(listing);
}

} // namespace tv::cli
