#include "Slicing/WindowPresets.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>

namespace tv {

namespace {

/// Percentiles of the voxels above 5 % of the value range (the tissue, not the air).
ValueWindow tissuePercentiles(const ImageF& volume, double lower, double upper) {
  float lo = INFINITY, hi = -INFINITY;
  for (float v : volume.voxels)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) return {double(lo), double(lo) + 1};
  const float threshold = lo + 0.05f * (hi - lo);
  std::vector<float> tissue;
  tissue.reserve(volume.voxels.size());
  for (float v : volume.voxels)
    if (v > threshold) tissue.push_back(v);
  auto percentile = [&](double p) {
    const std::size_t n = std::min(tissue.size() - 1, std::size_t(p / 100.0 * double(tissue.size() - 1) + 0.5));
    std::nth_element(tissue.begin(), tissue.begin() + std::ptrdiff_t(n), tissue.end());
    return double(tissue[n]);
  };
  if (tissue.empty()) return {double(lo), double(hi)};
  const double a = percentile(lower), b = percentile(upper);
  return b > a ? ValueWindow{a, b} : ValueWindow{double(lo), double(hi)};
}

} // namespace

const std::vector<std::string>& windowPresetNames() {
  static const std::vector<std::string> names{"brain", "t2", "pet-suv"};
  return names;
}

ValueWindow windowPreset(const std::string& name, const ImageF& volume, bool inSuv) {
  if (name == "brain") return tissuePercentiles(volume, 1, 98);
  if (name == "t2") return tissuePercentiles(volume, 1, 99.5);
  if (name == "pet-suv") {
    if (!inSuv) throw InputError("window preset pet-suv", "needs a PET volume in SUV (the series has no SUV conversion)");
    return {0, 6};
  }
  throw InputError("window preset", "unknown preset '" + name + "' (brain, t2, pet-suv)");
}

} // namespace tv
