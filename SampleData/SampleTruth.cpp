#include "SampleTruth.h"

#include "Core/ItkBridge.h"
#include "IO/NiftiIO.h"
#include "Tumor/OverlapStatistics.h"

#include <itkConnectedComponentImageFilter.h>

#include <cmath>
#include <stdexcept>

namespace tv::sample {

namespace {

nlohmann::json toJson(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json transformJson(const RigidTransform& t) {
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.push_back(t.rotation[c][r]);
  return {{"matrix", m}, {"translation", toJson(t.translation)}};
}

/// Nearest-neighbour value of `mask` at world point q, 0 outside; ties round up as ITK's
/// NearestNeighborInterpolateImageFunction does. Written out here, independent of ITK's
/// resampler, so the truth is a second method for what the tumor-index code computes.
struct NearestLookup {
  const ImageU8& mask;
  glm::dmat3 worldToIndexMatrix;
  glm::dvec3 origin;
  explicit NearestLookup(const ImageU8& m) : mask(m), origin(m.geometry.origin) {
    glm::dmat3 scale(1.0);
    for (int a = 0; a < 3; ++a) scale[a][a] = 1.0 / m.geometry.spacing[a];
    worldToIndexMatrix = scale * glm::inverse(m.geometry.direction);
  }
  std::uint8_t operator()(const glm::dvec3& q) const {
    const glm::dvec3 x = worldToIndexMatrix * (q - origin);
    long idx[3];
    for (int a = 0; a < 3; ++a) {
      idx[a] = long(std::floor(x[a] + 0.5));
      if (idx[a] < 0 || idx[a] >= long(mask.geometry.size[std::size_t(a)])) return 0;
    }
    return mask.at(std::size_t(idx[0]), std::size_t(idx[1]), std::size_t(idx[2]));
  }
};

int countComponents(const ImageU8& mask) {
  using In = itk::Image<std::uint8_t, 3>;
  using Out = itk::Image<std::uint32_t, 3>;
  auto filter = itk::ConnectedComponentImageFilter<In, Out>::New();
  filter->SetInput(viewAsItk(mask.geometry, mask.voxels.data()));
  filter->SetFullyConnected(true); // 26-connectivity
  filter->Update();
  return int(filter->GetObjectCount());
}

} // namespace

nlohmann::json computeSampleTruth(const SampleStudyDesign& design, const std::array<std::array<ImageU8, 3>, 2>& masks,
                                  const Geometry& grid, const std::filesystem::path& root) {
  nlohmann::json truth;
  truth["reference"] = {{"timepoint", "tp1"}, {"series", "T1"}};
  truth["convention"] = "transforms map points of the reference (fixed) space to the series (moving) space, LPS mm";
  truth["tumor_center"] = toJson(design.tumorCenter);
  ImageU8 index(grid, 0);
  const double voxelMl = grid.spacing.x * grid.spacing.y * grid.spacing.z / 1000.0;

  for (int tp = 0; tp < 2; ++tp) {
    const TimePointDesign& t = design.timePoints[std::size_t(tp)];
    nlohmann::json tpJson = {{"name", t.name}};
    for (int s = 0; s < 3; ++s) {
      const SeriesDesign& series = t.series[std::size_t(s)];
      const std::string file = "truth/" + t.name + "_" + series.name + "_from_reference.tfm";
      const std::string ownFile = "truth/" + t.name + "_" + series.name + "_from_" + t.name + "_T1.tfm";
      writeItkTransform(series.fromReference, (root / file).string());
      writeItkTransform(series.fromOwnT1, (root / ownFile).string());
      tpJson["transforms"][series.name] = {{"from_reference", transformJson(series.fromReference)},
                                           {"from_reference_file", file},
                                           {"from_own_t1", transformJson(series.fromOwnT1)},
                                           {"from_own_t1_file", ownFile}};
    }
    // Tumor index bits in reference space through the true transforms.
    std::array<ImageU8, 3> referenceMasks{ImageU8(grid, 0), ImageU8(grid, 0), ImageU8(grid, 0)};
    for (int s = 0; s < 3; ++s) {
      const NearestLookup lookup(masks[std::size_t(tp)][std::size_t(s)]);
      const RigidTransform& toSeries = t.series[std::size_t(s)].fromReference;
      for (std::size_t k = 0; k < grid.size[2]; ++k)
        for (std::size_t j = 0; j < grid.size[1]; ++j)
          for (std::size_t i = 0; i < grid.size[0]; ++i) {
            const std::size_t n = index.index(i, j, k);
            if (lookup(toSeries.apply(grid.indexToWorld(glm::dvec3(i, j, k)))) != 0) {
              referenceMasks[std::size_t(s)].voxels[n] = 1;
              index.voxels[n] |= std::uint8_t(1u << (s + 3 * tp));
            }
          }
    }
    std::array<std::int64_t, 8> regionVoxels{};
    for (std::uint8_t v : index.voxels) regionVoxels[(v >> (3 * tp)) & 7]++;
    for (int code = 1; code < 8; ++code) {
      if (regionVoxels[std::size_t(code)] == 0)
        throw std::logic_error(std::string("sample design leaves region ") + overlapRegionName(code) + " empty at " + t.name);
      tpJson["regions"][overlapRegionName(code)] = {{"voxels", regionVoxels[std::size_t(code)]},
                                             {"ml", double(regionVoxels[std::size_t(code)]) * voxelMl}};
    }
    for (int s = 0; s < 3; ++s) {
      std::int64_t total = 0;
      for (std::uint8_t v : referenceMasks[std::size_t(s)].voxels) total += v;
      const int components = countComponents(referenceMasks[std::size_t(s)]);
      if (components != t.designedComponents[std::size_t(s)])
        throw std::logic_error(std::string("sample design: ") + maskName(s) + " at " + t.name + " has " +
                               std::to_string(components) + " components, designed " +
                               std::to_string(t.designedComponents[std::size_t(s)]));
      tpJson["masks"][maskName(s)] = {{"voxels", total}, {"ml", double(total) * voxelMl}, {"components", components}};
    }
    truth["timepoints"].push_back(tpJson);
  }
  writeNifti(index, (root / "truth/index_reference.nii.gz").string());
  truth["index_file"] = "truth/index_reference.nii.gz";
  truth["index_bits"] = {{"T1", 0}, {"T2", 1}, {"PET", 2}, {"T1-2", 3}, {"T2-2", 4}, {"PET-2", 5}};
  for (const ShapeChange& c : design.changes)
    truth["changes"].push_back({{"mask", c.mask}, {"kind", c.kind}, {"center", toJson(c.center)}, {"radius_mm", c.radius}});
  const double decay = std::exp(-std::log(2.0) * 1800.0 / design.halfLifeSeconds);
  truth["pet"] = {{"injected_dose_bq", design.injectedDoseBq},
                  {"half_life_s", design.halfLifeSeconds},
                  {"patient_weight_kg", design.patientWeightKg},
                  {"injection_to_scan_s", 1800.0},
                  {"suv_factor", design.patientWeightKg * 1000.0 / (design.injectedDoseBq * decay)}};
  return truth;
}

} // namespace tv::sample
