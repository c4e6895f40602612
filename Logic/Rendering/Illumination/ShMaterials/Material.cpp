#include "Rendering/Illumination/ShMaterials/Material.h"

#include "Core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tv {

namespace {
constexpr double kPi = 3.14159265358979323846;

double parameter(const TransferFunction::Material& m, const std::string& name, double fallback, double lo, double hi,
                 const std::string& which) {
  const auto it = m.parameters.find(name);
  if (it == m.parameters.end()) return fallback;
  if (!(it->second >= lo && it->second <= hi))
    throw InputError(which, name + " " + std::to_string(it->second) + " outside " + std::to_string(lo) + " .. " + std::to_string(hi));
  return it->second;
}

std::string nameOf(const TransferFunction::Material& m) {
  char range[64];
  std::snprintf(range, sizeof range, " [%g, %g]", m.lo, m.hi);
  return "material " + m.type + range;
}
} // namespace

sh::Coefficients projectLobe(const LobeFunction& f, int samples) {
  const std::vector<glm::dvec3> directions = sh::sphereDirections(std::max(1, samples));
  const double weight = 4.0 * kPi / double(directions.size());
  sh::Coefficients c{};
  for (const glm::dvec3& w : directions) {
    const double v = f(w) * weight;
    if (v == 0.0) continue;
    const sh::Coefficients y = sh::evaluate(w);
    for (int k = 0; k < sh::kCoefficients; ++k) c[std::size_t(k)] += v * y[std::size_t(k)];
  }
  return c;
}

LobeFunction lobeOf(const TransferFunction::Material& m, LobeAxis& axis) {
  const std::string which = nameOf(m);
  for (const auto& [name, value] : m.parameters) {
    static const std::vector<std::string> known = {"albedo", "albedo_r", "albedo_g", "albedo_b", "exponent", "roughness", "g"};
    if (std::find(known.begin(), known.end(), name) == known.end()) throw InputError(which, "unknown parameter " + name);
  }
  if (m.type == "lambert") {
    axis = LobeAxis::Normal;
    return [](const glm::dvec3& w) { return std::max(0.0, w.z) / kPi; };
  }
  if (m.type == "phong") {
    axis = LobeAxis::Mirror;
    const double n = parameter(m, "exponent", 32, 0, 10000, which);
    return [n](const glm::dvec3& w) { return w.z > 0 ? (n + 1.0) / (2.0 * kPi) * std::pow(w.z, n) : 0.0; }; // integrates to 1
  }
  if (m.type == "ward") {
    axis = LobeAxis::Mirror;
    const double a = parameter(m, "roughness", 0.2, 0.01, 1, which);
    // Isotropic Ward with the viewer along the normal (+z): half vector h = normalize(w + z),
    // tan^2 of its angle to z; times cos(theta_i) so it integrates like the other lobes.
    return [a](const glm::dvec3& w) {
      if (w.z <= 1e-9) return 0.0;
      const glm::dvec3 h = glm::normalize(w + glm::dvec3(0, 0, 1));
      const double tan2 = (1.0 - h.z * h.z) / (h.z * h.z);
      return std::exp(-tan2 / (a * a)) / (4.0 * kPi * a * a * std::sqrt(w.z)) * w.z;
    };
  }
  if (m.type == "henyey-greenstein") {
    axis = LobeAxis::View;
    const double g = parameter(m, "g", 0, -0.99, 0.99, which);
    return [g](const glm::dvec3& w) { return (1.0 - g * g) / (4.0 * kPi * std::pow(1.0 + g * g - 2.0 * g * w.z, 1.5)); };
  }
  throw InputError(which, "unknown material type");
}

void checkMaterial(const TransferFunction::Material& m) {
  TransferFunction tf;
  tf.materials = {m};
  projectMaterials(tf, 1);
}

std::vector<TransferFunction::Material> materialsOf(const TransferFunction& tf) {
  std::vector<TransferFunction::Material> materials = tf.materials;
  if (materials.empty()) {
    TransferFunction::Material white;
    white.lo = -INFINITY;
    white.hi = INFINITY;
    white.type = "lambert";
    white.medium = "skin1";
    materials.push_back(white);
  }
  return materials;
}

std::vector<ProjectedMaterial> projectMaterials(const TransferFunction& tf, int samples) {
  std::vector<ProjectedMaterial> out;
  for (const TransferFunction::Material& m : materialsOf(tf)) {
    ProjectedMaterial p;
    p.lo = m.lo;
    p.hi = m.hi;
    const sh::Coefficients c = projectLobe(lobeOf(m, p.axis), samples);
    for (int l = 0; l < sh::kBands; ++l) p.band[std::size_t(l)] = float(std::sqrt(4.0 * kPi / (2.0 * l + 1.0)) * c[std::size_t(sh::index(l, 0))]);
    const std::string which = nameOf(m);
    const double albedo = parameter(m, "albedo", 1, 0, 1, which);
    p.albedo = glm::vec3(float(parameter(m, "albedo_r", albedo, 0, 1, which)), float(parameter(m, "albedo_g", albedo, 0, 1, which)),
                         float(parameter(m, "albedo_b", albedo, 0, 1, which)));
    if (m.type == "henyey-greenstein") p.g = parameter(m, "g", 0, -0.99, 0.99, which);
    if (!m.medium.empty()) {
      p.medium = dipoleMediumIndex(m.medium);
      if (p.medium < 0) {
        std::string names;
        for (const DipoleMedium& d : dipoleMedia()) names += (names.empty() ? "" : ", ") + std::string(d.name);
        throw InputError(which, "unknown medium " + m.medium + " (" + names + ")");
      }
    }
    out.push_back(p);
  }
  return out;
}

const std::vector<DipoleMedium>& dipoleMedia() {
  // Jensen et al. 2001, table 1: sigma_s' and sigma_a in mm^-1 for (R, G, B).
  static const std::vector<DipoleMedium> media = {
      {"apple", {2.29, 2.39, 1.97}, {0.0030, 0.0034, 0.046}},
      {"chicken1", {0.15, 0.21, 0.38}, {0.015, 0.077, 0.19}},
      {"chicken2", {0.19, 0.25, 0.32}, {0.018, 0.088, 0.20}},
      {"cream", {7.38, 5.47, 3.15}, {0.0002, 0.0028, 0.0163}},
      {"ketchup", {0.18, 0.07, 0.03}, {0.061, 0.97, 1.45}},
      {"marble", {2.19, 2.62, 3.00}, {0.0021, 0.0041, 0.0071}},
      {"potato", {0.68, 0.70, 0.55}, {0.0024, 0.0090, 0.12}},
      {"skimmilk", {0.70, 1.22, 1.90}, {0.0014, 0.0025, 0.0142}},
      {"skin1", {0.74, 0.88, 1.01}, {0.032, 0.17, 0.48}},
      {"skin2", {1.09, 1.59, 1.79}, {0.013, 0.070, 0.145}},
      {"wholemilk", {2.55, 3.21, 3.77}, {0.0011, 0.0024, 0.014}},
  };
  return media;
}

int dipoleMediumIndex(const std::string& name) {
  for (std::size_t i = 0; i < dipoleMedia().size(); ++i)
    if (name == dipoleMedia()[i].name) return int(i);
  return -1;
}

namespace {
/// Internal reflection parameter A from the diffuse Fresnel reflectance (Jensen et al. eq. 5 and after).
double internalReflection(double eta) {
  const double fdr = -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
  return (1.0 + fdr) / (1.0 - fdr);
}
} // namespace

glm::dvec3 dipoleProfile(const DipoleMedium& medium, double r) {
  const double a = internalReflection(medium.eta);
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double sa = medium.absorption[c], ss = medium.reducedScattering[c], st = sa + ss;
    const double alpha = ss / st, tr = std::sqrt(3.0 * sa * st);
    const double zr = 1.0 / st, zv = zr * (1.0 + 4.0 / 3.0 * a);
    const double dr = std::sqrt(r * r + zr * zr), dv = std::sqrt(r * r + zv * zv);
    out[c] = alpha / (4.0 * kPi) *
             (zr * (1.0 + tr * dr) * std::exp(-tr * dr) / (dr * dr * dr) + zv * (1.0 + tr * dv) * std::exp(-tr * dv) / (dv * dv * dv));
  }
  return out;
}

glm::dvec3 dipoleTotalReflectance(const DipoleMedium& medium) {
  const double a = internalReflection(medium.eta);
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double alpha = medium.reducedScattering[c] / (medium.reducedScattering[c] + medium.absorption[c]);
    const double s = std::sqrt(3.0 * (1.0 - alpha));
    out[c] = alpha / 2.0 * (1.0 + std::exp(-4.0 / 3.0 * a * s)) * std::exp(-s);
  }
  return out;
}

} // namespace tv
