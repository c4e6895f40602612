#pragma once
/// The ray-casting pass: for each pixel, march the ray through the volume's box in steps of
/// `stepMm`, sample, classify with the TF table, shade, and composite front to back.
/// Tiles of 16x16 pixels run in parallel (TBB); every pixel depends only on its own ray, so
/// the image is bitwise identical for any thread count.
#include "Core/Progress.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Illumination/AmbientOcclusion/LocalHistograms.h"
#include "Rendering/Illumination/ShMaterials/ShMaterialsShading.h"
#include "Rendering/Illumination/ShadowVolume/LightVolume.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShVolume.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/RenderResult.h"
#include "Rendering/Shading/NormalShading.h"

#include <cstdint>
#include <vector>

namespace tv {

struct RayCastInputs {
  const TransferFunctionTable* table = nullptr;
  const GradientVolume* gradients = nullptr;        ///< null: gradients on the fly
  const NormalVolume* normals = nullptr;            ///< null: normal codes on the fly (Blinn-Phong)
  const ShadingTable* shading = nullptr;            ///< Blinn-Phong models: this frame's shading of every normal
  const BrickMinMax* bricks = nullptr;              ///< null: no empty-space skipping
  const std::vector<std::uint8_t>* brickClasses = nullptr;
  const CellOccupancy* cells = nullptr;              ///< null: every cell is sampled
  const LightVolume* lightVolume = nullptr;          ///< shadow-volume model only
  const ShVolume* shVolume = nullptr;                ///< spherical-harmonics model only
  const LocalHistograms* aoHistograms = nullptr;     ///< ambient-occlusion model only
  const std::vector<float>* aoTable = nullptr;
  const ShMaterialsFrame* shMaterials = nullptr;     ///< sh-materials model only
};

/// Throws Cancelled (leaving `result` incomplete) when `progress` asks to stop.
void castRays(const RenderRequest& request, const RayCastInputs& inputs, RenderResult& result,
              ProgressReporter& progress = silentProgress());

} // namespace tv
