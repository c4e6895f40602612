#include "Rendering/Reference/ShMaterialsReference.h"

#include "Core/Error.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/Illumination/ShMaterials/Material.h"
#include "Rendering/Illumination/ShMaterials/ProbeImage.h"
#include "Rendering/Illumination/Slicing/SliceRenderer.h"
#include "Rendering/Reference/ReferenceKernel.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace tv::reference {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The probe's radiance toward a world direction, turned by the probe's rotation.
struct ProbeRadiance {
  bool disk = false;
  glm::dmat3 inverseRotation{1.0};
  ProbeImage image;                   ///< file probes
  glm::dvec3 toLight{0.0, 0.0, 1.0};  ///< disk: unrotated axis
  glm::dvec3 worldAxis{0.0, 0.0, 1.0}; ///< disk: its axis in the world this frame
  double cosRadius = 1;
  glm::dvec3 inside{0.0};  ///< disk: radiance within the cap, beyond the uniform part
  glm::dvec3 uniform{0.0}; ///< disk: the uniform environment (Blinn-Phong's ambient)

  /// File probes: all of it; the disk: the uniform part only (the cap is sampled apart).
  glm::dvec3 spherePart(const glm::dvec3& w) const { return disk ? uniform : image.at(inverseRotation * w); }
};

/// LightProbe::disk in radiance: sh::diskLight (unit power over the cap) times pi (1 - ambient)
/// colour, plus the uniform ambient colour.
ProbeRadiance probeOf(const RenderRequest& r) {
  const ShMaterialsSettings& s = r.shMaterials;
  ProbeRadiance p;
  p.inverseRotation = glm::transpose(probeRotation(s.probeRotationDeg));
  const std::string name = probeName(s);
  if (name != "disk") {
    p.image = ProbeImage::load(name);
    return p;
  }
  const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
  if (lights.empty()) throw InputError("render", "sh-materials with the disk probe needs a light");
  p.disk = true;
  p.toLight = glm::normalize(glm::dvec3(lights.front().toLight));
  p.worldAxis = probeRotation(s.probeRotationDeg) * p.toLight;
  const double radius = glm::radians(std::clamp(s.lightRadiusDeg, 0.1, 180.0));
  p.cosRadius = std::cos(std::clamp(radius, 1e-6, kPi));
  const glm::dvec3 color(lights.front().color);
  p.inside = color * ((1.0 - r.phong.ambient) * kPi / (2.0 * kPi * (1.0 - p.cosRadius)));
  p.uniform = color * r.phong.ambient;
  return p;
}

struct Lobe {
  LobeAxis axis = LobeAxis::Normal;
  LobeFunction f;
  glm::dvec3 albedo{1.0};
};

template <typename T>
class Shading final : public SampleShading {
public:
  Shading(const Image<T>& volume, TransferFunctionTable table, const RenderRequest& r, const ReferenceSettings& s)
      : table_(std::move(table)), kernel_(volume, table_, LightDefinition{}, s), settings_(s), probe_(probeOf(r)),
        lengthMm_(std::max(0.0, r.shMaterials.rayLengthMm)), projected_(projectMaterials(r.transferFunction, 16)) {
    const std::vector<TransferFunction::Material> materials = materialsOf(r.transferFunction);
    for (std::size_t i = 0; i < materials.size(); ++i) {
      Lobe lobe;
      lobe.f = lobeOf(materials[i], lobe.axis);
      lobe.albedo = glm::dvec3(projected_[i].albedo);
      lobes_.push_back(std::move(lobe));
    }
    const int n = std::max(1, s.directions);
    for (int i = 0; i < n; ++i) lattice_.push_back(glm::dvec2((i + 0.5) / n, std::fmod(i * 0.6180339887498949, 1.0)));
  }

  glm::vec3 shade(const glm::dvec3& q, float value, const glm::vec3& rgb, const glm::dvec3& rayDirection,
                  std::uint64_t stream) const override {
    const glm::vec3 g = opacityGradient(kernel_.sampler(), table_, glm::vec3(q), Interpolation::Trilinear);
    const glm::dvec3 world(kernel_.space().indexGradientToWorld * g);
    const double norm = glm::length(world);
    const glm::dvec3 toEye = -rayDirection;
    const glm::dvec3 normal = norm > 1e-6 ? -world / norm : toEye; // homogeneous material faces the viewer (as the model)
    const Lobe& m = lobes_[lobes_.size() == 1 ? 0 : std::size_t(materialAt(projected_, value))];
    glm::dvec3 axis = normal;
    if (m.axis == LobeAxis::Mirror) axis = 2.0 * glm::dot(normal, toEye) * normal - toEye;
    else if (m.axis == LobeAxis::View) axis = rayDirection;
    axis = glm::normalize(axis);
    glm::dvec3 u, v;
    perpendicularBasis(axis, u, v);
    const std::uint64_t key = mix(settings_.seed * 0x100000001b3ull ^ mix(stream));
    // Sum of M T Li over the directions of a cap (-1: the sphere) times its solid angle / N.
    auto integrate = [&](const glm::dvec3& capAxis, double cosHalfAngle, std::uint64_t capKey, auto&& radiance) {
      glm::dvec3 cu, cv;
      perpendicularBasis(capAxis, cu, cv);
      const double shiftU = uniform01(capKey * 2 + 1), shiftV = uniform01(capKey * 2 + 2);
      glm::dvec3 sum(0.0);
      for (const glm::dvec2& l : lattice_) {
        const double a = std::fmod(l.x + shiftU, 1.0), b = std::fmod(l.y + shiftV, 1.0);
        const double c = 1.0 - a * (1.0 - cosHalfAngle), s = std::sqrt(std::max(0.0, 1.0 - c * c)), phi = 2.0 * kPi * b;
        const glm::dvec3 w = cu * (s * std::cos(phi)) + cv * (s * std::sin(phi)) + capAxis * c;
        const double material = m.f(glm::dvec3(glm::dot(w, u), glm::dot(w, v), glm::dot(w, axis)));
        if (material == 0.0) continue;
        const glm::dvec3 li = radiance(w);
        if (li == glm::dvec3(0.0)) continue;
        sum += material * li * double(kernel_.transmittance(q, w, lengthMm_));
      }
      return sum * (2.0 * kPi * (1.0 - cosHalfAngle) / double(lattice_.size()));
    };
    glm::dvec3 light = integrate(glm::dvec3(0.0, 0.0, 1.0), -1.0, key, [&](const glm::dvec3& w) { return probe_.spherePart(w); });
    if (probe_.disk)
      light += integrate(probe_.worldAxis, probe_.cosRadius, mix(key), [&](const glm::dvec3&) { return probe_.inside; });
    return rgb * glm::vec3(m.albedo * light);
  }

private:
  TransferFunctionTable table_; // before kernel_, which holds a reference to it
  ReferenceKernel<T> kernel_;
  ReferenceSettings settings_;
  ProbeRadiance probe_;
  double lengthMm_;
  std::vector<ProjectedMaterial> projected_; ///< ranges and albedos (what the model's materialAt reads)
  std::vector<Lobe> lobes_;
  std::vector<glm::dvec2> lattice_;
};

std::unique_ptr<const SampleShading> makeShading(const RenderRequest& r, const ReferenceSettings& s) {
  TransferFunctionTable table = referenceTable(r);
  return std::visit([&](auto* image) -> std::unique_ptr<const SampleShading> {
    using T = typename std::remove_pointer_t<decltype(image)>::ValueType;
    return std::make_unique<Shading<T>>(*image, table, r, s);
  }, r.volume);
}

} // namespace

LightDefinition shMaterialsReference(const RenderRequest& r) {
  const ShMaterialsSettings& s = r.shMaterials;
  LightDefinition d;
  d.shading = makeShading;
  d.lengthMm = s.rayLengthMm;
  d.cosHalfAngle = std::cos(glm::radians(std::clamp(s.lightRadiusDeg, 0.1, 180.0)));
  d.ambient = r.phong.ambient;
  std::ostringstream key;
  key.precision(10);
  key << "probe " << probeName(s) << " rotation " << s.probeRotationDeg << " materials " << r.transferFunction.materialsFingerprint();
  d.key = key.str();
  return d;
}

} // namespace tv::reference
