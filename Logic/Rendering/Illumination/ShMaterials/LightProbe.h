#pragma once
/// Light probes Li for sh-materials: environment maps in latitude-longitude layout projected
/// onto real SH per colour channel, the procedural probes shipped in Resources/LightProbes/,
/// and the disk light as a probe.
///
/// Layout: column x is the azimuth phi = 2 pi (x + 0.5) / width about the patient's superior
/// axis (+z, LPS), row y the polar angle theta = pi (y + 0.5) / height from +z (top row: up).
/// Pixels are radiance; PNG pixels are sRGB and decoded to linear.
#include "Rendering/Illumination/ShMaterials/ShMaterialsSettings.h"
#include "Rendering/SphericalHarmonics/SphericalHarmonics.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace tv {

struct ProbeImage;

struct LightProbe {
  std::array<sh::Coefficients, 3> rgb{}; ///< radiance per channel

  /// Projects a lat-long map given per pixel (linear radiance): each pixel weighted by its
  /// exact solid angle (2 pi / width) (cos theta0 - cos theta1).
  static LightProbe fromLatLong(int width, int height, const std::function<glm::dvec3(int x, int y)>& radiance);
  /// A lat-long map read by ProbeImage (PNG or Radiance .hdr).
  static LightProbe fromImage(const ProbeImage& image);
  /// "sky" or "studio" (Resources/LightProbes/NAME.png), or a .png or .hdr path (ProbeImage::load:
  /// one-line tv::InputError naming the file when it is not a 2:1 lat-long image).
  static LightProbe load(const std::string& nameOrPath);
  /// The disk light toward `toLight` (unit): radius in radians, radiance such that a white
  /// Lambert surface facing it reflects `(1 - ambient) color`; plus a uniform environment
  /// that adds `ambient color` to every such surface.
  static LightProbe disk(const glm::dvec3& toLight, double radius, const glm::dvec3& color, double ambient);

  /// g(w) = f(rotation^T w), by sh::Rotation (the coefficients, never the map).
  LightProbe rotated(const glm::dmat3& rotation) const;
  /// The integral of the radiance over the sphere, per channel.
  glm::dvec3 power() const;
};

/// The probe a request lights with: its probePath when set, else "disk", "sky" or "studio".
std::string probeName(const ShMaterialsSettings& settings);
/// The turn of the probe by `degrees` about the patient's superior axis (+z).
glm::dmat3 probeRotation(double degrees);

/// The direction of lat-long pixel centre (x, y) in a width x height map.
glm::dvec3 latLongDirection(int x, int y, int width, int height);

/// The procedural probes as functions of direction (linear radiance in [0, 1]): "sky" (a
/// blue sky over a brown ground with a bright horizon band) and "studio" (a warm key light
/// up front-left and a cool fill right, over a dim grey room).
glm::dvec3 proceduralProbe(const std::string& name, const glm::dvec3& direction);
/// The procedural probe sampled into an 8-bit sRGB lat-long map (what the generator writes
/// to Resources/LightProbes/NAME.png), row-major, top row first.
std::vector<std::uint8_t> proceduralProbeImage(const std::string& name, int width, int height);
/// The names proceduralProbe knows.
const std::vector<std::string>& proceduralProbeNames();

} // namespace tv
