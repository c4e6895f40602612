#pragma once
/// A volume as the 2D views show it: PET in SUV (body weight) when its tags allow it, the
/// series' DICOM WindowCenter/WindowWidth when present (the default window, as clinical
/// viewers start), the unit of its values for the readout.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Slicing/WindowPresets.h"

#include <optional>
#include <string>

namespace tv {

struct DisplayVolume {
  ImageF image;
  std::string modality;                 ///< "MR", "PT", ... ("" for NIfTI)
  std::string unit;                     ///< "SUV" or "Bq/ml" for PET, "" otherwise
  bool suv = false;                     ///< values are SUV
  std::optional<ValueWindow> dicomWindow; ///< in the values as held (SUV when converted)
};

/// Loads the volume `uid` of a NIfTI file, DICOM file or series folder (empty uid: the only one).
DisplayVolume loadDisplayVolume(const std::string& path, const std::string& uid = "", ProgressReporter& progress = silentProgress());
/// The window to start with: the DICOM window when present, else SUV 0..6 for PET in SUV,
/// else the value range.
ValueWindow defaultWindow(const DisplayVolume& volume);

} // namespace tv
