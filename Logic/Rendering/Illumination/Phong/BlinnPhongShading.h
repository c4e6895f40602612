#pragma once
/// The shading policies of the ray-cast Blinn-Phong models: per-voxel normal codes shaded
/// through the frame's ShadingTable (RayCastInputs::shading), the corners' shades blended.
///  - BlinnPhongCachedNormals: the normal volume is cached and the interpolation trilinear
///    (the common case, the fastest loop);
///  - BlinnPhongShading<Reaching>: any interpolation, codes cached or computed per corner,
///    the light reaching the sample given by Reaching (UnitLight: all of it; the shadow
///    volume's LightVolumeReaching: what its light volume lets through).
#include "Rendering/Shading/NormalShading.h"
#include "Rendering/Shading/ShadingPolicy.h"

namespace tv {

/// All the light reaches every sample.
struct UnitLight {
  struct Frame {};
  static Frame frame(const ShadingSetup&) { return {}; }
  static TV_INLINE glm::vec3 at(const Frame&, const glm::vec3&) { return glm::vec3(1.f); }
};

struct BlinnPhongCachedNormals {
  static constexpr bool alwaysTrilinear = true;
  struct Frame {
    const ShadingTable* shading;
    const std::uint16_t* codes;
  };
  static Frame frame(const ShadingSetup& s) { return {s.inputs.shading, s.inputs.normals->codes.data()}; }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame& f, const VolumeSampler<T>&, const GridCell& cell, const glm::vec3&, const glm::vec3& rgb) {
    const std::uint16_t* codes = f.codes + cell.base;
    return f.shading->shade(rgb, cell, [codes](std::size_t offset) { return codes[offset]; }, glm::vec3(1.f));
  }
};

template <typename Reaching>
struct BlinnPhongShading {
  static constexpr bool alwaysTrilinear = false;
  struct Frame {
    const ShadingTable* shading;
    const NormalVolume* normals; ///< null: codes computed per corner (no memory for the volume)
    glm::mat3 indexGradientToWorld;
    typename Reaching::Frame reaching;
  };
  static Frame frame(const ShadingSetup& s) {
    return {s.inputs.shading, s.inputs.normals, s.space.indexGradientToWorld, Reaching::frame(s)};
  }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame& f, const VolumeSampler<T>& sampler, const GridCell& cell, const glm::vec3& q,
                                   const glm::vec3& rgb) {
    const glm::vec3 reaching = Reaching::at(f.reaching, q);
    if (f.normals) {
      const std::uint16_t* codes = f.normals->codes.data() + cell.base;
      return f.shading->shade(rgb, cell, [codes](std::size_t offset) { return codes[offset]; }, reaching);
    }
    return f.shading->shade(rgb, cell, [&](std::size_t offset) { return voxelNormalCode(sampler, f.indexGradientToWorld, cell.base + offset); },
                            reaching);
  }
};

} // namespace tv
