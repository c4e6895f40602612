#pragma once
/// The per-point integrals of ReferenceLighting.h for one volume type (shared by
/// referenceLight and the reference renderer). Internal to Rendering/Reference.
#include "Rendering/Compositing.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/Reference/LightDefinition.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/VolumeSampler.h"

#include <cstdint>
#include <vector>

namespace tv::reference {

/// splitmix64: a well-mixed 64-bit value per (seed, stream, index); by hand because the
/// point's random numbers must not depend on a generator's state (any thread order).
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline double uniform01(std::uint64_t x) { return double(mix(x) >> 11) * (1.0 / 9007199254740992.0); }


template <typename T>
class ReferenceKernel {
public:
  ReferenceKernel(const Image<T>& volume, const TransferFunctionTable& table, const LightDefinition& light,
                  const ReferenceSettings& settings)
      : sampler_(volume), table_(table), light_(light), settings_(settings), space_(IndexSpace::of(volume.geometry)),
        boxHi_(space_.boxHi) {
    const int n = std::max(1, settings.directions);
    for (int i = 0; i < n; ++i) // rank-1 lattice in the unit square (equal-area on the cap)
      lattice_.push_back(glm::dvec2((i + 0.5) / n, std::fmod(i * 0.6180339887498949, 1.0)));
  }

  const IndexSpace& space() const { return space_; }
  const VolumeSampler<T>& sampler() const { return sampler_; }

  /// Transmittance from index point q along the world direction w over `lengthMm`.
  float transmittance(const glm::dvec3& q, const glm::dvec3& w, double lengthMm) const {
    const glm::vec3 d(space_.vector(w)), start(q);
    const double h = settings_.visibilityStepMm;
    float t = 1.f;
    for (double s = 0; s < lengthMm; s += h) {
      const double len = std::min(h, lengthMm - s);
      const glm::vec3 p = start + d * float(s + 0.5 * len);
      if (p.x < 0.f || p.y < 0.f || p.z < 0.f || p.x > boxHi_.x || p.y > boxHi_.y || p.z > boxHi_.z) break;
      const float a = table_.lookup(sampler_.trilinear(p)).a;
      if (a > 0.f) t *= 1.f - correctedOpacity(a, float(len));
      if (t < 1e-5f) return 0.f;
    }
    return t;
  }

  /// Mean transmittance over the cap of directions within acos(cosHalfAngle) of `axis`
  /// (the sphere for -1), the lattice shifted by the point's random numbers.
  double capMean(const glm::dvec3& q, const glm::dvec3& axis, double cosHalfAngle, double lengthMm, std::uint64_t key) const {
    glm::dvec3 u = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    u = glm::normalize(u - axis * glm::dot(u, axis));
    const glm::dvec3 v = glm::cross(axis, u);
    const double shiftU = uniform01(key * 2 + 1), shiftV = uniform01(key * 2 + 2);
    double sum = 0;
    for (const glm::dvec2& l : lattice_) {
      const double a = std::fmod(l.x + shiftU, 1.0), b = std::fmod(l.y + shiftV, 1.0);
      const double c = 1.0 - a * (1.0 - cosHalfAngle), s = std::sqrt(std::max(0.0, 1.0 - c * c));
      const double phi = 6.283185307179586 * b;
      sum += transmittance(q, u * (s * std::cos(phi)) + v * (s * std::sin(phi)) + axis * c, lengthMm);
    }
    return sum / double(lattice_.size());
  }

  /// The light factor at index point q; `stream` picks the point's random numbers.
  double light(const glm::dvec3& q, std::uint64_t stream) const {
    const std::uint64_t key = mix(settings_.seed * 0x100000001b3ull ^ mix(stream));
    switch (light_.integral) {
    case LightIntegral::One: return 1.0;
    case LightIntegral::Sphere: return capMean(q, light_.axis, -1.0, light_.lengthMm, key);
    case LightIntegral::Cone: return capMean(q, light_.axis, light_.cosHalfAngle, light_.lengthMm, key);
    case LightIntegral::LightRay: {
      const glm::dvec3 d = space_.vector(light_.axis);
      const double exit = intersectExit(q, d);
      return transmittance(q, light_.axis, exit);
    }
    case LightIntegral::DiskAndSphere:
      return (1.0 - light_.ambient) * capMean(q, light_.axis, light_.cosHalfAngle, light_.lengthMm, key) +
             light_.ambient * capMean(q, light_.axis, -1.0, light_.lengthMm, mix(key));
    }
    return 1.0;
  }

private:
  double intersectExit(const glm::dvec3& q, const glm::dvec3& d) const {
    double exit = 1e300;
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0) exit = std::min(exit, (boxHi_[a] - q[a]) / d[a]);
      else if (d[a] < 0) exit = std::min(exit, -q[a] / d[a]);
    }
    return std::max(0.0, exit);
  }

  VolumeSampler<T> sampler_;
  const TransferFunctionTable& table_;
  LightDefinition light_;
  ReferenceSettings settings_;
  IndexSpace space_;
  glm::vec3 boxHi_;
  std::vector<glm::dvec2> lattice_;
};

} // namespace tv::reference
