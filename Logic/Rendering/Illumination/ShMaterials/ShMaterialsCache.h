#pragma once
/// What sh-materials keeps between frames, with the effect graph's rules (5.4.1): the
/// coefficient volumes Lmi depend on (volume, TF points, bands, chroma bands, samples, grid
/// scale, ray length, bleeding); the projected materials on the TF's materials and the
/// material samples; the per-point material index (only with several materials and
/// scattering) and the scattering pass (only with scattering) on Lmi and the materials. The
/// probe file is read once per name; turning the probe or the light rebuilds nothing, and a
/// material change within the same TF redoes only the material projections and what reads them.
#include "Core/Progress.h"
#include "Rendering/Illumination/ShMaterials/Scattering.h"
#include "Rendering/Illumination/ShMaterials/ShMaterialsShading.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/RenderRequest.h"

#include <memory>
#include <string>
#include <vector>

namespace tv {

class ShMaterialsCache {
public:
  struct Counters {
    int lmiBuilds = 0, materialBuilds = 0, materialIndexBuilds = 0, scatteringBuilds = 0, probeLoads = 0;
  };

  /// The frame's shading inputs; appends what it built to `built` ("shm-lmi", "shm-materials",
  /// "shm-material-index", "shm-scattering", "shm-probe") and a memory note to `notes`.
  ShMaterialsFrame frame(const RenderRequest& r, const TransferFunctionTable& table, const BrickLookup& bricks,
                         std::vector<std::string>& built, std::vector<std::string>& notes, ProgressReporter& progress);
  std::size_t bytes() const;
  const Counters& counters() const { return counters_; }

private:
  struct LmiKey {
    const void* voxels = nullptr;
    std::size_t count = 0;
    std::uint64_t version = 0, tf = 0;
    int bands = 0, chroma = 0, samples = 0;
    double scale = 0, rayLength = 0;
    bool operator==(const LmiKey& o) const {
      return voxels == o.voxels && count == o.count && version == o.version && tf == o.tf && bands == o.bands && chroma == o.chroma &&
             samples == o.samples && scale == o.scale && rayLength == o.rayLength;
    }
  };
  LmiKey lmiKey_;
  std::unique_ptr<ShmCoefficients> lmi_;
  std::uint64_t materialsKey_ = 0;
  int materialSamples_ = 0;
  std::unique_ptr<std::vector<ProjectedMaterial>> materials_;
  std::vector<std::uint8_t> materialIndex_;
  std::array<int, 2> materialIndexOf_{-1, -1}; ///< (lmi build, material build) it belongs to
  std::unique_ptr<ShmCoefficients> scattered_;
  std::array<int, 2> scatteredOf_{-1, -1};
  double scatteredRadius_ = -1;
  std::string probeName_;
  std::unique_ptr<LightProbe> probe_;
  Counters counters_;
};

} // namespace tv
