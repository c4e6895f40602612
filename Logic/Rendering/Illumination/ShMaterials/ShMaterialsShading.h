#pragma once
/// The per-sample shading of sh-materials: equation 5.1 with the triple product done the
/// thesis's simpler way (eq. 5.6), as two double products multiplied:
///   L(x, wo) = TF colour * albedo * [integral of M Li] * [integral of L'mi Li] / [integral of Li]
/// per channel. The first is the material's lobe turned to its axis (the normal, the mirror
/// direction of the view, or the view ray) against the probe; the second the environmental
/// term against the probe, divided by the probe's power so it is the fraction of the probe's
/// light that reaches x (1 unoccluded, as in the thesis's figures), and the product keeps the
/// units of radiance. Not physically exact (the thesis says so too): M and L'mi are not
/// multiplied direction by direction.
#include "Rendering/Illumination/ShMaterials/CoefficientVolumes.h"
#include "Rendering/Illumination/ShMaterials/Material.h"

#include <array>
#include <vector>

namespace tv {

struct ShMaterialsFrame {
  const ShmCoefficients* environment = nullptr;             ///< L'mi (or Lmi without scattering)
  const std::vector<ProjectedMaterial>* materials = nullptr;
  std::array<std::array<float, sh::kCoefficients>, 3> probe{}; ///< Li per channel, this frame's rotation
  glm::vec3 inversePower{1.f};                              ///< 1 / integral of Li, per channel
  glm::mat3 worldToIndex{1.f};
  float lookupDistanceMm = 1.f; ///< the environment is read this far outside the surface (one grid spacing)
  int bands = 4;

  /// The shaded colour of a sample: TF colour `rgb`, scalar `value` (picks the material),
  /// index point `q`, world opacity gradient (points into the material), the viewing ray's
  /// world direction (unit).
  glm::vec3 shade(const glm::vec3& rgb, float value, const glm::vec3& q, const glm::vec3& worldGradient,
                  const glm::vec3& rayDirection) const;
};

} // namespace tv
