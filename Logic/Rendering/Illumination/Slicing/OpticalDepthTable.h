#pragma once
/// The transfer function's opacity as optical depth per mm, sigma = -log(1 - alpha), on the
/// TF table's grid and blended between entries the same way. A segment of length L then has
/// opacity 1 - exp(-sigma L) - one float exp instead of correctedOpacity's double log1p and
/// expm1 per sample (those were a third of the SH build's profile and most of the slice
/// models' view pass) - and a ray's transmittance is exp(-sum of sigma L).
#include "Core/Inline.h"
#include "Rendering/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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
    return glm::vec4(v[0], v[1], v[2], sigma > 0.f ? segmentOpacity(sigma * lengthMm) : 0.f);
  }

  /// 1 - exp(-depth) for depth >= 0, inline: libm's expm1f was a call per sample, ~10 % of a
  /// slice model's frame (perf, tv_slice_model_benchmark Frame/half_angle). Below 0.5 the
  /// Taylor series of expm1 to the 8th power (its error there below 1.4e-8 of the result),
  /// above it 1 - exp(-depth) with Cephes' expf: range reduction by ln 2 in two parts, a
  /// degree-5 polynomial, 2^k by the exponent bits (1 ulp; the result is at least 0.39 there,
  /// so the subtraction loses nothing). Within 2e-7 of std::expm1 everywhere
  /// (OpticalDepthTable test).
  static TV_INLINE float segmentOpacity(float depth) {
    if (depth < 0.5f) {
      const float d = depth;
      return d * (1.f - d * (1.f / 2) * (1.f - d * (1.f / 3) * (1.f - d * (1.f / 4) * (1.f - d * (1.f / 5) * (1.f - d * (1.f / 6) *
                                                                                     (1.f - d * (1.f / 7) * (1.f - d * (1.f / 8))))))));
    }
    if (!(depth < 87.f)) return 1.f; // exp(-87) is below float's smallest normal
    const float x = -depth;
    const int k = int(x * 1.44269504088896341f - 0.5f); // round to nearest (x < 0: truncation is toward zero)
    const float r = (x - float(k) * 0.693359375f) - float(k) * -2.12194440e-4f;
    const float p = ((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r + 4.1665795894e-2f) * r + 1.6666665459e-1f) * r +
                    5.0000001201e-1f;
    const float e = (p * r * r + r) + 1.f;
    std::uint32_t bits;
    std::memcpy(&bits, &e, sizeof bits);
    bits += std::uint32_t(k) << 23; // times 2^k (k >= -126 here: no denormals)
    float scaled;
    std::memcpy(&scaled, &bits, sizeof scaled);
    return 1.f - scaled;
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
