#include "Rendering/Illumination/ShMaterials/ShMaterialsCache.h"

#include "Core/Error.h"
#include "Rendering/IndexSpace.h"
#include "Rendering/Shading/BlinnPhong.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

namespace tv {

namespace {
std::string megabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", double(bytes) / 1e6);
  return text;
}
} // namespace

ShMaterialsFrame ShMaterialsCache::frame(const RenderRequest& r, const TransferFunctionTable& table, const BrickLookup& bricks,
                                         std::vector<std::string>& built, std::vector<std::string>& notes, ProgressReporter& progress) {
  const ShMaterialsSettings& s = r.shMaterials;
  const Geometry& g = *volumeGeometry(r.volume);
  const int bands = std::clamp(s.bands, 1, sh::kBands);
  const LmiKey key{volumeVoxels(r.volume), volumeVoxelCount(r.volume), r.volumeVersion, r.transferFunction.fingerprint(), bands,
                   s.bleeding ? std::clamp(s.chromaBands, 1, bands) : 0, std::max(1, s.samples), s.resolutionScale, s.rayLengthMm};
  if (!lmi_ || !(lmiKey_ == key)) {
    lmi_ = std::make_unique<ShmCoefficients>(
        std::visit([&](auto* image) { return ShmCoefficients::build(*image, table, bricks, s, progress); }, r.volume));
    lmiKey_ = key;
    ++counters_.lmiBuilds;
    built.push_back("shm-lmi");
  }
  const std::uint64_t materialsKey = r.transferFunction.materialsFingerprint();
  if (!materials_ || materialsKey_ != materialsKey || materialSamples_ != s.materialSamples) {
    materials_ = std::make_unique<std::vector<ProjectedMaterial>>(projectMaterials(r.transferFunction, std::max(1, s.materialSamples)));
    if (materials_->size() > 255) throw InputError("materials", "at most 255 materials per transfer function");
    materialsKey_ = materialsKey;
    materialSamples_ = s.materialSamples;
    ++counters_.materialBuilds;
    built.push_back("shm-materials");
  }
  const ShmCoefficients* environment = lmi_.get();
  if (s.scattering && materialsScatter(*materials_)) {
    const std::array<int, 2> of{counters_.lmiBuilds, counters_.materialBuilds};
    if (materials_->size() > 1 && materialIndexOf_ != of) { // one material: every point has it, nothing to look up
      materialIndex_ = std::visit([&](auto* image) { return gridMaterials(*image, *lmi_, *materials_); }, r.volume);
      materialIndexOf_ = of;
      ++counters_.materialIndexBuilds;
      built.push_back("shm-material-index");
    }
    if (materials_->size() == 1) materialIndex_.clear();
    // |N(x)| = 10 % of the largest extent (5.4.2): a radius of 5 %.
    const glm::dvec3 extent = glm::dvec3(double(g.size[0] - 1), double(g.size[1] - 1), double(g.size[2] - 1)) * g.spacing;
    const double radius = s.scatteringRadiusMm > 0 ? s.scatteringRadiusMm : 0.05 * std::max({extent.x, extent.y, extent.z});
    if (!scattered_ || scatteredOf_ != of || scatteredRadius_ != radius) {
      scattered_ = std::make_unique<ShmCoefficients>(scatterCoefficients(*lmi_, *materials_, materialIndex_, radius, progress));
      scatteredOf_ = of;
      scatteredRadius_ = radius;
      ++counters_.scatteringBuilds;
      built.push_back("shm-scattering");
    }
    environment = scattered_.get();
  }

  const std::string name = !s.probePath.empty() ? s.probePath : s.probe == 1 ? "sky" : s.probe == 2 ? "studio" : "disk";
  LightProbe probe;
  if (name == "disk") {
    const std::vector<ShadingLight> lights = worldLights(r.lights, r.camera);
    if (lights.empty()) throw InputError("render", "sh-materials with the disk probe needs a light");
    probe = LightProbe::disk(glm::normalize(glm::dvec3(lights.front().toLight)), glm::radians(std::clamp(s.lightRadiusDeg, 0.1, 180.0)),
                             glm::dvec3(lights.front().color), r.phong.ambient);
  } else {
    if (!probe_ || probeName_ != name) {
      probe_ = std::make_unique<LightProbe>(LightProbe::load(name));
      probeName_ = name;
      ++counters_.probeLoads;
      built.push_back("shm-probe");
    }
    probe = *probe_;
  }
  if (s.probeRotationDeg != 0) {
    const double a = glm::radians(s.probeRotationDeg);
    probe = probe.rotated(glm::dmat3(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1)); // about +z (superior)
  }

  ShMaterialsFrame f;
  f.environment = environment;
  f.materials = materials_.get();
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < std::size_t(sh::kCoefficients); ++k) f.probe[c][k] = int(k) < bands * bands ? float(probe.rgb[c][k]) : 0.f;
  const glm::dvec3 power = probe.power();
  for (int c = 0; c < 3; ++c) f.inversePower[c] = power[c] > 1e-12 ? float(1.0 / power[c]) : 0.f;
  f.worldToIndex = glm::mat3(IndexSpace::of(g).worldToIndex);
  f.lookupDistanceMm = float(std::min({lmi_->spacingMm.x, lmi_->spacingMm.y, lmi_->spacingMm.z}));
  f.bands = bands;
  std::string note = "sh-materials: coefficient volumes " + megabytes(environment->bytes() + (environment != lmi_.get() ? lmi_->bytes() : 0));
  if (lmi_->chroma > 0)
    note += "; chroma in " + std::to_string(lmi_->chroma) + " of " + std::to_string(lmi_->luma) + " coefficients saves " +
            megabytes(lmi_->uncompressedBytes() - lmi_->bytes()) + " per volume against three full-band colour volumes";
  notes.push_back(note);
  return f;
}

std::size_t ShMaterialsCache::bytes() const {
  return (lmi_ ? lmi_->bytes() : 0) + (scattered_ ? scattered_->bytes() : 0) + materialIndex_.size() +
         (materials_ ? materials_->size() * sizeof(ProjectedMaterial) : 0);
}

} // namespace tv
