#include "Slicing/DisplayVolume.h"

#include "IO/VolumeSource.h"

#include <algorithm>

namespace tv {

DisplayVolume loadDisplayVolume(const std::string& path, const std::string& uid, ProgressReporter& progress) {
  const VolumeListing listing = describeVolumes(path, progress);
  DisplayVolume out;
  out.image = loadVolume(listing, uid, progress);
  const VolumeDescription* chosen = nullptr;
  for (const VolumeDescription& d : listing.volumes)
    if (uid.empty() || d.uid == uid) chosen = chosen ? chosen : &d;
  if (!chosen) return out;
  out.modality = chosen->modality;
  double factor = 1.0;
  if (chosen->suv) {
    out.unit = chosen->suv->available ? "SUV" : "Bq/ml";
    if (chosen->suv->available) {
      out.suv = true;
      factor = chosen->suv->factor;
      for (float& v : out.image.voxels) v = float(double(v) * factor);
    }
  }
  if (chosen->dicom && chosen->dicom->windowCenter && chosen->dicom->windowWidth)
    out.dicomWindow = ValueWindow::fromWidthLevel(*chosen->dicom->windowWidth * factor, *chosen->dicom->windowCenter * factor);
  return out;
}

ValueWindow defaultWindow(const DisplayVolume& volume) {
  if (volume.dicomWindow) return *volume.dicomWindow;
  if (volume.suv) return windowPreset("pet-suv", volume.image, true);
  const ValueRange range = valueRange(volume.image);
  return {range.min, std::max(double(range.max), double(range.min) + 1e-6)};
}

} // namespace tv
