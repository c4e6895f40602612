#pragma once
/// A light probe's pixels: a latitude-longitude radiance map (layout of LightProbe.h) read
/// from a PNG (sRGB, decoded to linear) or a Radiance .hdr (linear), checked to be 2:1. What
/// LightProbe projects onto SH, and what the brute-force reference samples directly.
#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace tv {

struct ProbeImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> radiance; ///< linear, row-major, top row (up, +z) first

  /// "sky" or "studio" (Resources/LightProbes/NAME.png), or a path ending in .png or .hdr.
  /// One-line tv::InputError naming the file: missing, not an image, not 2:1.
  static ProbeImage load(const std::string& nameOrPath);
  /// The radiance toward the world direction `w` (unit): the pixel it falls in (the map is
  /// constant over each pixel, as LightProbe::fromLatLong integrates it).
  glm::dvec3 at(const glm::dvec3& w) const;
};

} // namespace tv
