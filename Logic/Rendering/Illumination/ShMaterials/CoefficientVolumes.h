#pragma once
/// The environmental term Lmi of sh-materials (thesis 5.4 and 5.4.1): per point of a grid
/// coarser than the volume, the light arriving from every direction, projected onto SH.
///
/// Rays leave each grid point over the sphere, or over the hemisphere facing away from the
/// material and a ring below it whose width grows with the point's transparency (the cut-off
/// angle alpha = transparency pi / 2 and the density 1 / 2 pi (sin alpha + 1) of eq. 5.4); each
/// ray marches with a step growing along it and composites front to back. Shadows only: the
/// ray's transmittance (one grey volume). With colour bleeding: the composited TF colour of
/// what the ray passed plus the transmitted environment, per channel, stored as luminance
/// and two chroma volumes (YCoCg), chroma with fewer bands (5.5).
/// Depends on the volume and the TF (colour and opacity), never on the light, the probe or M.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Illumination/ShMaterials/ShMaterialsSettings.h"
#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tv {

struct ShmCoefficients {
  std::array<int, 3> size{};
  glm::vec3 volumeToGrid{1.f}; ///< grid index = volume index * this
  glm::dvec3 spacingMm{1.0};   ///< grid spacing along each axis
  int luma = 16;               ///< coefficients of the luminance (or grey) volume: bands^2
  int chroma = 0;              ///< coefficients of each chroma volume (0: grey, no bleeding)
  std::vector<float> values;   ///< per point: luma Y, then chroma Co, then chroma Cg
  std::vector<std::uint8_t> near; ///< per point: 1 when projected (near material), 0 when far from any (left unoccluded)

  template <typename T>
  static ShmCoefficients build(const Image<T>& volume, const TransferFunctionTable& table, const BrickLookup& bricks,
                               const ShMaterialsSettings& settings, ProgressReporter& progress = silentProgress());

  int stride() const { return luma + 2 * chroma; }
  std::size_t points() const { return std::size_t(size[0]) * std::size_t(size[1]) * std::size_t(size[2]); }
  std::size_t bytes() const { return values.size() * sizeof(float); }
  /// The bytes three full-band colour volumes would take (what the chroma compression saves against).
  std::size_t uncompressedBytes() const { return points() * 3 * std::size_t(luma) * sizeof(float); }
  /// Per channel, the integral of Lmi times the probe (`probe[c]` holds at least `luma`
  /// coefficients) at a volume-index point, trilinear between grid points.
  glm::vec3 integrate(const glm::vec3& volumeIndex, const std::array<std::array<float, sh::kCoefficients>, 3>& probe) const;
};

/// The value an unoccluded point stores: Lmi = 1 in every direction, c_00 = 2 sqrt(pi).
constexpr float kUnoccludedDc = 3.5449077018110318f;

} // namespace tv
