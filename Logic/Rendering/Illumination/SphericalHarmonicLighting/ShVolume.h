#pragma once
/// Spherical harmonic lighting (Ritschel 2007; thesis 3.3.3): the visibility of the sphere
/// of directions at each point, projected onto real SH up to band 3 and stored on a grid
/// coarser than the volume. Visibility rays march with a step that grows along the ray (near
/// occluders matter most). Depends on the volume and the TF only: a light of any direction,
/// size or colour is a coefficient vector dotted with it, and rotating the light rotates
/// that vector (sh::Rotation), never the volume. Grid points that no frame can read (no
/// brick that may be visible within two grid spacings) are not projected: they hold the
/// visibility of the open sky.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"

#include <array>
#include <vector>

namespace tv {

struct ShVolume {
  std::array<int, 3> size{};
  glm::vec3 volumeToSh{1.f}; ///< SH-grid index = volume index * this
  int coefficients = 16;     ///< bands^2
  std::vector<float, ZeroPageAllocator<float>> values; ///< per grid point, `coefficients` floats (zero pages: no fill before the build writes them)

  template <typename T>
  /// `cells` (classified under the same table and bricks), when given, spares interpolating
  /// samples in cells of zero opacity (the same values).
  static ShVolume build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup& bricks,
                        const SphericalHarmonicsSettings& settings, ProgressReporter& progress = silentProgress(),
                        const CellOccupancy* cells = nullptr);
  /// The lit fraction at a volume-index point: trilinear visibility coefficients dotted with
  /// `light` (at least `coefficients` values).
  float dot(const glm::vec3& volumeIndex, const float* light) const;
  std::size_t bytes() const { return values.size() * sizeof(float); }
};

/// The light of a frame in SH: the disk light of `settings` toward `toLight` (unit, world)
/// with weight 1 - ambient, plus a uniform environment with weight `ambient`.
std::array<float, sh::kCoefficients> shLightCoefficients(const glm::dvec3& toLight, const SphericalHarmonicsSettings& settings,
                                                          double ambient);

} // namespace tv
