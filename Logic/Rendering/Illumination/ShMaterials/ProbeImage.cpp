#include "Rendering/Illumination/ShMaterials/ProbeImage.h"

#include "Core/Error.h"
#include "Core/Resources.h"
#include "IO/PngIO.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/Illumination/ShMaterials/RgbeImage.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace tv {

namespace {
constexpr double kPi = 3.14159265358979323846;

double srgbToLinear(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

ProbeImage fromPng(const std::string& path) {
  RgbImage png;
  try {
    png = readPng(path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("not a light probe PNG: ") + e.what());
  }
  std::array<float, 256> linear{};
  for (int v = 0; v < 256; ++v) linear[std::size_t(v)] = float(srgbToLinear(v / 255.0));
  ProbeImage image;
  image.width = png.width;
  image.height = png.height;
  image.radiance.resize(std::size_t(png.width) * std::size_t(png.height));
  for (std::size_t n = 0; n < image.radiance.size(); ++n)
    image.radiance[n] = glm::vec3(linear[png.rgb[3 * n]], linear[png.rgb[3 * n + 1]], linear[png.rgb[3 * n + 2]]);
  return image;
}

ProbeImage fromHdr(const std::string& path) {
  const RgbeImage hdr = RgbeImage::read(path);
  ProbeImage image;
  image.width = hdr.width;
  image.height = hdr.height;
  image.radiance.resize(std::size_t(hdr.width) * std::size_t(hdr.height));
  for (std::size_t n = 0; n < image.radiance.size(); ++n) image.radiance[n] = glm::vec3(hdr.rgb[3 * n], hdr.rgb[3 * n + 1], hdr.rgb[3 * n + 2]);
  return image;
}
} // namespace

ProbeImage ProbeImage::load(const std::string& nameOrPath) {
  const auto& names = proceduralProbeNames();
  const bool procedural = std::find(names.begin(), names.end(), nameOrPath) != names.end();
  const std::string path = procedural ? resourcesFolder() + "/LightProbes/" + nameOrPath + ".png" : nameOrPath;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "no such light probe file (or one of: disk, sky, studio)");
  const std::string extension = lowerExtension(path);
  if (extension != ".png" && extension != ".hdr")
    throw InputError(path, "a light probe is a lat-long .png or Radiance .hdr image");
  ProbeImage image = extension == ".hdr" ? fromHdr(path) : fromPng(path);
  if (image.width != 2 * image.height || image.height < 1)
    throw InputError(path, "a lat-long light probe is twice as wide as high; this one is " + std::to_string(image.width) + " x " +
                               std::to_string(image.height));
  for (const glm::vec3& l : image.radiance)
    if (!(std::isfinite(l.r) && std::isfinite(l.g) && std::isfinite(l.b))) throw InputError(path, "light probe has non-finite radiance");
  return image;
}

glm::dvec3 ProbeImage::at(const glm::dvec3& w) const {
  // The inverse of latLongDirection: phi = 2 pi (x + 0.5) / width, theta = pi (y + 0.5) / height.
  const double theta = std::acos(std::clamp(w.z, -1.0, 1.0));
  double phi = std::atan2(w.y, w.x);
  if (phi < 0) phi += 2.0 * kPi;
  const int x = std::clamp(int(phi / (2.0 * kPi) * width), 0, width - 1);
  const int y = std::clamp(int(theta / kPi * height), 0, height - 1);
  return glm::dvec3(radiance[std::size_t(y) * std::size_t(width) + std::size_t(x)]);
}

} // namespace tv
