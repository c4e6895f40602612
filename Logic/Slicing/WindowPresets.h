#pragma once
/// Window/level presets of the 2D views (value lo..hi -> black..white). MR values have no
/// absolute scale, so the MR presets are percentiles of the volume's tissue voxels (those
/// above 5 % of the value range, which leaves out the air around the head):
///   brain   T1: 1st..98th percentile (grey and white matter spread, bright fat saturated);
///   t2      T2: 1st..99.5th percentile (CSF, the brightest tissue, kept below white);
///   pet-suv PET in SUV: 0..6 (the clinical scale; needs the volume in SUV).
#include "Core/Image.h"

#include <optional>
#include <string>
#include <vector>

namespace tv {

struct ValueWindow {
  double lo = 0, hi = 1;
  double width() const { return hi - lo; }
  double level() const { return 0.5 * (lo + hi); }
  static ValueWindow fromWidthLevel(double width, double level) { return {level - 0.5 * width, level + 0.5 * width}; }
};

/// The preset names, in menu order.
const std::vector<std::string>& windowPresetNames();
/// The window of a preset for this volume; `inSuv`: the volume's values are SUV. Throws
/// InputError naming the preset when it does not apply (pet-suv without SUV, unknown name).
ValueWindow windowPreset(const std::string& name, const ImageF& volume, bool inSuv);

} // namespace tv
