#pragma once
/// Plain parameter data of one render, shared by every pass (and by a later GPU backend).
#include "Core/Image.h"
#include "Rendering/Camera.h"
#include "Rendering/TransferFunction.h"
#include "Rendering/VolumeRef.h"
#include "Rendering/VolumeSampler.h"

#include <cstdint>
#include <vector>

namespace tv {

struct RenderLight {
  double azimuthDeg = 0, elevationDeg = 0; ///< relative to the camera; (0, 0) is a headlight
  glm::dvec3 color{1.0};
  double intensity = 1.0;
  /// When set, the light is fixed in the scene: `worldToLight` (unit, LPS) points from the
  /// scene toward the light, and moving the camera leaves its light volume valid.
  bool fixedInWorld = false;
  glm::dvec3 worldToLight{0.0, 0.0, 1.0};
};

enum class IlluminationModel { None, Phong, ShadowVolume };

/// Shadow volume propagation (Ropinski et al. 2010): a light volume propagated slice by
/// slice from the face of the box that receives most light; each voxel is fed by a cone of
/// the previous slice.
struct ShadowVolumeSettings {
  double resolutionScale = 0.5; ///< light-volume voxels per volume voxel along each axis
  double coneAngleDeg = 10.0;   ///< half opening angle of the cone each voxel gathers from
  int coneSamples = 5;          ///< samples of the previous slice per voxel (1 = hard shadows)
};

struct RayCastSettings {
  double stepMm = 0.5;
  double earlyTerminationOpacity = 0.99; ///< stop a ray once this much is accumulated (1 = never)
  bool emptySpaceSkipping = true;
  int brickSize = 8;
  Interpolation interpolation = Interpolation::Trilinear;
  /// Accumulated opacity at which a ray records its depth and first-hit position.
  double surfaceOpacity = 0.5;
};

struct BlinnPhongSettings {
  double ambient = 0.3, diffuse = 0.7, specular = 0.25, shininess = 24.0;
};

struct ScreenSpaceSettings {
  bool ssao = false;
  double ssaoRadiusPx = 12, ssaoStrength = 1.0;
  int ssaoSamples = 16;
  bool ssaoColorBleeding = false;
  bool depthDarkening = false;
  double depthDarkeningSigmaPx = 6, depthDarkeningStrength = 1.0;
  bool contours = false;
  double silhouetteThreshold = 0.08; ///< depth jump, relative to the depth range, of a silhouette
  double innerContourThreshold = 0.03; ///< the same for a thin inner contour
};

struct RenderRequest {
  VolumeRef volume{static_cast<const ImageF*>(nullptr)};
  std::uint64_t volumeVersion = 0; ///< bump when the voxels change (cache key)
  TransferFunction transferFunction;
  Camera camera;
  std::vector<RenderLight> lights{RenderLight{}};
  IlluminationModel model = IlluminationModel::Phong;
  RayCastSettings rayCast;
  BlinnPhongSettings phong;
  ShadowVolumeSettings shadowVolume;
  ScreenSpaceSettings screenSpace;
  int width = 256, height = 256;
  int threads = 0; ///< 0: all cores
};

} // namespace tv
