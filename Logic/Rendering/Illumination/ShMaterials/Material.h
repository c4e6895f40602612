#pragma once
/// Material functions M of sh-materials (thesis 5.4.3): reflectance lobes and phase
/// functions, each projected onto SH once (1250 directions by default) in its own lobe frame,
/// where the lobe's axis is +z, then turned to its axis per sample by the rotation of a zonal
/// function (exact: sh::Rotation of a zonal vector, in closed form).
///
/// Parameters in the TF JSON (defaults in brackets): all types "albedo" [1] (or "albedo_r",
/// "_g", "_b"); "phong" "exponent" [32] (lobe (n + 1) / 2 pi cos^n, integral 1, about the
/// mirror direction); "ward" "roughness" [0.2] (isotropic Ward at normal incidence, used as a
/// lobe about the mirror direction); "henyey-greenstein" "g" [0] (about the direction of the
/// viewing ray: g > 0 scatters forward); "lambert" clamped cosine / pi about the normal.
/// "medium": a Jensen et al. (2001) material name, the subsurface medium of the scattering pass.
///
/// Measured BRDFs (MERL) are not on these machines; projectLobe takes any function of the
/// incoming direction, so a tabulated BRDF is one more lobe function.
#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"
#include "Rendering/TransferFunction.h"

#include <functional>
#include <string>
#include <vector>

namespace tv {

enum class LobeAxis { Normal, Mirror, View };

/// A material's lobe as a function of the incoming direction in its lobe frame.
using LobeFunction = std::function<double(const glm::dvec3& incoming)>;

/// sum over `samples` even directions (sh::sphereDirections) of f Y 4 pi / samples.
sh::Coefficients projectLobe(const LobeFunction& f, int samples);

/// One projected material: its range, lobe and (when it has one) its subsurface medium.
struct ProjectedMaterial {
  double lo = 0, hi = 0;
  LobeAxis axis = LobeAxis::Normal;
  glm::vec3 albedo{1.f};
  /// Zonal coefficients (m = 0) of the lobe per band times sqrt(4 pi / (2l + 1)): the factor
  /// the rotation to an axis a gives, c_lm = band[l] Y_lm(a).
  std::array<float, sh::kBands> band{};
  int medium = -1; ///< index into dipoleMedia(), or -1
  double g = 0;    ///< Henyey-Greenstein asymmetry (its in-scattering redistribution), else 0
};

/// The lobe of a TF material (InputError naming the material for bad parameters).
LobeFunction lobeOf(const TransferFunction::Material& material, LobeAxis& axis);
/// Throws InputError for a material whose parameters or medium this model does not know (the
/// TF reader calls it, so the error names the file).
void checkMaterial(const TransferFunction::Material& material);
/// The TF's materials, or (a TF without any) the one white Lambert over all values, medium skin1.
std::vector<TransferFunction::Material> materialsOf(const TransferFunction& tf);
/// Every material of the TF projected with `samples` directions; a TF without materials has
/// one: white Lambert over all values, medium skin1.
std::vector<ProjectedMaterial> projectMaterials(const TransferFunction& tf, int samples);
/// The material whose range holds `value` (the first one when none does).
inline int materialAt(const std::vector<ProjectedMaterial>& materials, float value) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (value >= materials[i].lo && value <= materials[i].hi) return int(i);
  return 0;
}

/// Subsurface media measured by Jensen, Marschner, Levoy and Hanrahan (2001), table 1:
/// reduced scattering and absorption coefficients per mm for red, green, blue; eta 1.3.
struct DipoleMedium {
  const char* name;
  glm::dvec3 reducedScattering, absorption;
  double eta = 1.3;
};
const std::vector<DipoleMedium>& dipoleMedia();
int dipoleMediumIndex(const std::string& name); ///< -1 when unknown

/// The single-dipole diffuse reflectance profile Rd(r) (per mm^2) at distance r mm, per channel.
glm::dvec3 dipoleProfile(const DipoleMedium& medium, double r);
/// Its integral over the plane, the total diffuse reflectance (Jensen et al. eq. 6), per channel.
glm::dvec3 dipoleTotalReflectance(const DipoleMedium& medium);

} // namespace tv
