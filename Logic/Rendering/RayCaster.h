#pragma once
/// The ray-casting pass: for each pixel, march the ray through the volume's box in steps of
/// `stepMm`, sample, classify with the TF table, shade, and composite front to back.
/// Tiles of 16x16 pixels run in parallel (TBB); every pixel depends only on its own ray, so
/// the image is bitwise identical for any thread count.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/Illumination/ShadowVolume/LightVolume.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/RenderResult.h"
#include "Rendering/Shading/NormalShading.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace tv {

struct RayCastInputs {
  const TransferFunctionTable* table = nullptr;
  const GradientVolume* gradients = nullptr;        ///< null: gradients on the fly
  const NormalVolume* normals = nullptr;            ///< null: normal codes on the fly (Blinn-Phong)
  const ShadingTable* shading = nullptr;            ///< Blinn-Phong models: this frame's shading of every normal
  const BrickMinMax* bricks = nullptr;              ///< null: no empty-space skipping
  const std::vector<std::uint8_t>* brickClasses = nullptr;
  const std::vector<std::uint8_t>* brickReach = nullptr; ///< null: a visible region is one brick
  const CellOccupancy* cells = nullptr;              ///< null: every cell is sampled
  const LightVolume* lightVolume = nullptr;          ///< shadow-volume model only
  const ShVolume* shVolume = nullptr;                ///< spherical-harmonics model only
  const LocalHistograms* aoHistograms = nullptr;     ///< ambient-occlusion model only
  const std::vector<float>* aoTable = nullptr;
  /// A model's own prepared structure (its descriptor's prepare sets it, its shading policy
  /// reads it), for models that need no field of their own here.
  const void* prepared = nullptr;
  /// What `prepared` points into when the model builds it per frame (not in the effect graph):
  /// held for the frame.
  std::shared_ptr<const void> owned;
};

/// The ray loop with one shading policy (Shading/ShadingPolicy.h); instantiated for each of
/// Illumination/ShadingPolicies.h. Throws Cancelled (leaving `result` incomplete) when
/// `progress` asks to stop.
template <typename Policy>
void castRaysWith(const RenderRequest& request, const RayCastInputs& inputs, RenderResult& result, ProgressReporter& progress);

/// castRaysWith the policy the request's model picks for this frame (its descriptor's castRays).
void castRays(const RenderRequest& request, const RayCastInputs& inputs, RenderResult& result,
              ProgressReporter& progress = silentProgress());

/// Whether the renderer's loops compiled a second time for AVX2 + FMA run (the ray caster's
/// tiles, the slice models' light and view passes): the CPU has both, and TV_RAYCAST_BASELINE
/// is not set in the environment (to compare with or profile the baseline build; read per
/// frame, so a test can compare both). A fused multiply-add rounds once where the baseline
/// rounds twice: images may differ from the baseline's in the last bits.
bool avx2FmaKernels();

} // namespace tv
