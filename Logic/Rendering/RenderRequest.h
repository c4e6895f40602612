#pragma once
/// Plain parameter data of one render, shared by every pass (and by a later GPU backend).
#include "Core/Image.h"
#include "Rendering/Camera.h"
#include "Rendering/Illumination/ShMaterials/ShMaterialsSettings.h"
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

/// The illumination models (thesis chapter 3); Auto picks one per thesis 6.5.
enum class IlluminationModel {
  None,
  Phong,
  ShadowVolume,
  HalfAngle,
  DirectionalOcclusion,
  MultidirectionalOcclusion,
  SphericalHarmonics,
  AmbientOcclusion,
  ShMaterials, ///< thesis chapter 5 (Illumination/ShMaterials/)
  Auto
};

/// Shadow volume propagation (Ropinski et al. 2010): a light volume propagated slice by
/// slice from the face of the box that receives most light; each voxel is fed by a cone of
/// the previous slice.
struct ShadowVolumeSettings {
  double resolutionScale = 0.5; ///< light-volume voxels per volume voxel along each axis
  double coneAngleDeg = 10.0;   ///< half opening angle of the cone each voxel gathers from
  int coneSamples = 5;          ///< samples of the previous slice per voxel (1 = hard shadows)
  /// Chromatic scattering: of the light a voxel removes, this fraction per channel is
  /// scattered on toward the light's travel instead of absorbed (0 = grey shadows; skin-like
  /// materials let red through, so their shadows glow red). Per channel the transmitted light
  /// is arriving * (1 - alpha * (1 - scattering)).
  glm::dvec3 scatteringColor{0.0};
};

/// Half angle slicing (Kniss et al. 2002): slices perpendicular to the half vector, a view
/// buffer and a light buffer updated per slice.
struct HalfAngleSettings {
  int slices = 512;            ///< across the volume's box along the slice normal
  int lightBufferSize = 128;   ///< light-buffer texels along its longer side (`tumorvis bench accuracy` sweeps it: error and time)
  double scatteringConeDeg = 0; ///< forward-scattering blur of the light buffer (0 = hard shadows)
  int scatteringSamples = 7;
  double scatteringLengthMm = 16; ///< see OcclusionSettings::coneLengthMm
};

/// Directional (Schott et al. 2009) and multidirectional (Soltészová et al. 2010) occlusion:
/// view-aligned slices, an occlusion buffer blurred within a cone toward the light.
struct OcclusionSettings {
  int slices = 512;
  double coneAngleDeg = 30; ///< half opening angle of the occlusion cone
  /// The blur of one slice is a disk of radius tan(angle) sqrt(gap * coneLength): repeated
  /// over slices the blur spreads like diffusion, and with this radius it reaches the cone's
  /// radius (coneLength tan(angle)) after coneLength for any slice count. (A radius of
  /// gap tan(angle), as in Schott et al., shrinks the halo as slices are added.)
  double coneLengthMm = 16;
  int samples = 9;          ///< occlusion-buffer samples per texel and slice (on a disk)
  int bufferSize = 128;     ///< occlusion-buffer texels along its longer side (`tumorvis bench accuracy` sweeps it: error and time)
};

/// Spherical harmonic lighting (Ritschel 2007): per-voxel visibility by Monte Carlo rays,
/// projected onto real SH into a coarser coefficient volume; an SH-projected disk light.
struct SphericalHarmonicsSettings {
  int bands = 4;                ///< 1..4 (1, 4, 9 or 16 coefficients)
  int samples = 64;             ///< visibility rays per coefficient voxel (stratified)
  double resolutionScale = 0.25; ///< coefficient voxels per volume voxel along each axis
  double rayLengthMm = 40;      ///< how far a visibility ray looks
  double lightRadiusDeg = 20;   ///< angular radius of the disk light
};

/// Dynamic ambient occlusion (Ropinski et al. 2008): local histograms of each voxel's
/// neighbourhood (concentric layers within a radius), clustered by k-means; a transfer-
/// function change recomputes only the per-cluster occlusion table.
struct AmbientOcclusionSettings {
  double radiusMm = 8;           ///< 0: no occlusion
  int layers = 3;                ///< concentric shells within the radius
  int bins = 16;                 ///< histogram bins over the volume's value range
  int clusters = 0;              ///< k-means clusters (0: one table row per grid point; clusters band, issue 21)
  double resolutionScale = 0.5;  ///< histogram voxels per volume voxel along each axis
};

/// What the user is looking for, for IlluminationModel::Auto (thesis 6.5).
enum class ViewingTask { RelativeDepth, AbsoluteDepth, RelativeSize };

struct RayCastSettings {
  double stepMm = 0.5;
  double earlyTerminationOpacity = 0.99; ///< stop a ray once this much is accumulated (1 = never)
  bool emptySpaceSkipping = true;
  int brickSize = 8; // voxels per brick edge (best of 2..16 with leaping and the reach: tv_raycast_benchmark, README "Speed goals")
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
  HalfAngleSettings halfAngle;
  OcclusionSettings directionalOcclusion;
  OcclusionSettings multidirectionalOcclusion;
  SphericalHarmonicsSettings sphericalHarmonics;
  AmbientOcclusionSettings ambientOcclusion;
  ShMaterialsSettings shMaterials;
  ViewingTask task = ViewingTask::RelativeDepth;
  ScreenSpaceSettings screenSpace;
  int width = 256, height = 256;
  int threads = 0; ///< 0: all cores
};

} // namespace tv
