#include "Rendering/Illumination/ShMaterials/LightProbe.h"

#include "Core/Error.h"
#include "Rendering/Illumination/ShMaterials/ProbeImage.h"
#include "Rendering/Illumination/Slicing/SliceRenderer.h"

#include <algorithm>
#include <cmath>

namespace tv {

namespace {
constexpr double kPi = 3.14159265358979323846;

double linearToSrgb(double l) {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}
double smooth(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
/// A soft round light of angular radius `radius` around `axis`: 1 inside, fading over 30 %.
double softSpot(const glm::dvec3& w, const glm::dvec3& axis, double radius) {
  const double angle = std::acos(std::clamp(glm::dot(w, glm::normalize(axis)), -1.0, 1.0));
  return 1.0 - smooth(0.7 * radius, 1.3 * radius, angle);
}
} // namespace

glm::dvec3 latLongDirection(int x, int y, int width, int height) {
  const double phi = 2.0 * kPi * (x + 0.5) / width, theta = kPi * (y + 0.5) / height;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

LightProbe LightProbe::fromLatLong(int width, int height, const std::function<glm::dvec3(int, int)>& radiance) {
  // A lat-long map is constant over each pixel: the exact projection integrates the basis
  // over the pixel. 3 x 3 sub-points, even in cos(theta) and phi (so equal solid angle),
  // take that integral; the pixel centre alone leaves errors of ~1e-3 in band 2.
  constexpr int kSub = 3;
  LightProbe p;
  for (int y = 0; y < height; ++y) {
    const double z0 = std::cos(kPi * y / height), z1 = std::cos(kPi * (y + 1) / height);
    const double solidAngle = 2.0 * kPi / width * (z0 - z1);
    for (int x = 0; x < width; ++x) {
      sh::Coefficients b{};
      for (int a = 0; a < kSub; ++a)
        for (int c = 0; c < kSub; ++c) {
          const double z = z0 + (z1 - z0) * (a + 0.5) / kSub, phi = 2.0 * kPi * (x + (c + 0.5) / kSub) / width;
          const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
          const sh::Coefficients y1 = sh::evaluate({r * std::cos(phi), r * std::sin(phi), z});
          for (int k = 0; k < sh::kCoefficients; ++k) b[std::size_t(k)] += y1[std::size_t(k)] / (kSub * kSub);
        }
      const glm::dvec3 l = radiance(x, y) * solidAngle;
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < sh::kCoefficients; ++k) p.rgb[std::size_t(c)][std::size_t(k)] += l[c] * b[std::size_t(k)];
    }
  }
  return p;
}

LightProbe LightProbe::fromImage(const ProbeImage& image) {
  return fromLatLong(image.width, image.height,
                     [&](int x, int y) { return glm::dvec3(image.radiance[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]); });
}

LightProbe LightProbe::load(const std::string& nameOrPath) { return fromImage(ProbeImage::load(nameOrPath)); }

std::string probeName(const ShMaterialsSettings& s) {
  return !s.probePath.empty() ? s.probePath : s.probe == 1 ? "sky" : s.probe == 2 ? "studio" : "disk";
}

glm::dmat3 probeRotation(double degrees) {
  const double a = glm::radians(degrees);
  return glm::dmat3(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1);
}

LightProbe LightProbe::disk(const glm::dvec3& toLight, double radius, const glm::dvec3& color, double ambient) {
  glm::dvec3 u, v;
  perpendicularBasis(toLight, u, v);
  // sh::diskLight has unit power: a Lambert surface facing it receives about 1 / pi of
  // it as reflected radiance, hence the factor pi; the uniform environment of radiance 1
  // makes a white Lambert surface reflect 1.
  const sh::Coefficients d = sh::Rotation(glm::dmat3(u, v, toLight)).apply(sh::diskLight(radius));
  LightProbe p;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < sh::kCoefficients; ++k)
      p.rgb[std::size_t(c)][std::size_t(k)] = color[c] * ((1.0 - ambient) * kPi * d[std::size_t(k)] + (k == 0 ? ambient * 2.0 * std::sqrt(kPi) : 0.0));
  return p;
}

LightProbe LightProbe::rotated(const glm::dmat3& rotation) const {
  const sh::Rotation r(rotation);
  LightProbe p;
  for (std::size_t c = 0; c < 3; ++c) p.rgb[c] = r.apply(rgb[c]);
  return p;
}

glm::dvec3 LightProbe::power() const {
  // The integral of Y_00 = 1 / (2 sqrt(pi)) over the sphere is 2 sqrt(pi); the other bands integrate to 0.
  return glm::dvec3(rgb[0][0], rgb[1][0], rgb[2][0]) * (2.0 * std::sqrt(kPi));
}

const std::vector<std::string>& proceduralProbeNames() {
  static const std::vector<std::string> names = {"sky", "studio"};
  return names;
}

glm::dvec3 proceduralProbe(const std::string& name, const glm::dvec3& w) {
  if (name == "sky") {
    const glm::dvec3 zenith(0.25, 0.45, 0.9), horizon(0.95, 0.95, 0.9), ground(0.22, 0.16, 0.1);
    if (w.z >= 0) return glm::mix(horizon, zenith, smooth(0.0, 0.6, w.z));
    return glm::mix(horizon, ground, smooth(0.0, 0.15, -w.z));
  }
  if (name == "studio") {
    // Patient coordinates (LPS): anterior is -y. Key up front-left (+x is the patient's left), fill right.
    const glm::dvec3 key(1.0, 0.82, 0.6), fill(0.45, 0.6, 1.0), room(0.06, 0.06, 0.07);
    return room + key * softSpot(w, {0.5, -0.7, 0.5}, 0.45) + fill * 0.6 * softSpot(w, {-0.8, -0.4, 0.1}, 0.6);
  }
  throw InputError(name, "not a procedural light probe (sky, studio)");
}

std::vector<std::uint8_t> proceduralProbeImage(const std::string& name, int width, int height) {
  std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height) * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 l = proceduralProbe(name, latLongDirection(x, y, width, height));
      for (int c = 0; c < 3; ++c)
        out[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(c)] = std::uint8_t(std::lround(linearToSrgb(l[c]) * 255.0));
    }
  return out;
}

} // namespace tv
