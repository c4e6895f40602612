#pragma once
/// The transfer function's opacity as optical depth per mm, sigma = -log(1 - alpha), on the
/// TF table's grid and blended between entries the same way. A segment of length L then has
/// opacity 1 - exp(-sigma L) - one float exp instead of correctedOpacity's double log1p and
/// expm1 per sample (those were a third of the SH build's profile and most of the slice
/// models' view pass) - and a ray's transmittance is exp(-sum of sigma L).
#include "Rendering/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tv {

class OpticalDepthTable {
public:
  explicit OpticalDepthTable(const TransferFunctionTable& table) : view_(table), sigma_(table.entries.size()) {
    for (std::size_t e = 0; e < sigma_.size(); ++e) {
      const double a = std::clamp(double(table.entries[e].a), 0.0, 1.0);
      sigma_[e] = a >= 1.0 ? kOpaque : float(-std::log1p(-a));
    }
  }
  /// Optical depth per mm of a sample value.
  float perMm(float x) const {
    float f;
    const int e = entry(x, f);
    return sigma_[std::size_t(e)] * (1.f - f) + sigma_[std::size_t(e + view_.next)] * f;
  }
  /// Straight colour of a sample value and the opacity of a segment of `lengthMm` through it.
  glm::vec4 segment(float x, float lengthMm) const {
    float f;
    const int e = entry(x, f);
    const float sigma = sigma_[std::size_t(e)] * (1.f - f) + sigma_[std::size_t(e + view_.next)] * f;
    const auto& v = view_.entries[e] * (1.f - f) + view_.entries[e + view_.next] * f;
    return glm::vec4(v[0], v[1], v[2], sigma > 0.f ? -std::expm1(-sigma * lengthMm) : 0.f);
  }

  /// The entries and the blend's numbers, for kernels that look up many samples at once.
  const std::vector<float>& entries() const { return sigma_; }
  const TransferFunctionTable::View& view() const { return view_; }

private:
  static constexpr float kOpaque = 1e4f; ///< alpha 1: no light passes 0.01 mm (finite, so blends stay finite)
  int entry(float x, float& fraction) const {
    const float t = std::min(view_.last, std::max(0.f, (x - view_.lo) * view_.scale));
    const int e = std::min(int(t), view_.lastLow);
    fraction = t - float(e);
    return e;
  }
  TransferFunctionTable::View view_;
  std::vector<float> sigma_;
};

} // namespace tv
