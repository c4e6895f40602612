#pragma once
/// The sh-materials model's shading policy (Shading/ShadingPolicy.h): the frame's probe and
/// materials over the cached coefficient volumes (ShMaterialsFrame::shade, eq. 5.6), which the
/// descriptor prepares per frame and hands over in RayCastInputs::prepared.
#include "Rendering/Illumination/ShMaterials/ShMaterialsShading.h"
#include "Rendering/Shading/ShadingPolicy.h"

namespace tv {

struct ShmShading {
  static constexpr bool alwaysTrilinear = false;
  struct Frame {
    const ShMaterialsFrame* shm;
    IndexSpace space;
    glm::mat3 indexToWorld;
    glm::vec3 qEye; ///< the eye in index space: every ray starts there (Camera::PixelRays)
    const GradientVolume* gradients; ///< null: gradients on the fly
    const TransferFunctionTable* table;
    Interpolation interpolation;
  };
  static Frame frame(const ShadingSetup& s) {
    return {static_cast<const ShMaterialsFrame*>(s.inputs.prepared), s.space, glm::mat3(glm::inverse(s.space.worldToIndex)),
            glm::vec3(s.space.point(s.request.camera.eye)), s.inputs.gradients, s.inputs.table, s.request.rayCast.interpolation};
  }
  template <typename T>
  static TV_INLINE glm::vec3 shade(const Frame& f, const VolumeSampler<T>& sampler, const GridCell& cell, const glm::vec3& q,
                                   const glm::vec3& rgb) {
    const glm::vec3 g = f.gradients ? f.gradients->trilinearAt(cell) : opacityGradient(sampler, *f.table, q, f.interpolation);
    // The scalar picks the material, sampled as the classification sampled it.
    const float value = f.interpolation == Interpolation::Trilinear ? sampler.trilinearAt(cell) : sampler.nearestAt(cell);
    const glm::vec3 rayDirection = glm::normalize(f.indexToWorld * (q - f.qEye));
    return f.shm->shade(rgb, value, q, f.space.indexGradientToWorld * g, rayDirection);
  }
};

} // namespace tv
