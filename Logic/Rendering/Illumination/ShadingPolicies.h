#pragma once
/// Every shading policy the ray caster instantiates its loop for (RayCaster.cpp): one line
/// per policy. A ray-cast model whose shading is new adds its policy here; one that reuses a
/// policy adds nothing.
#include "Rendering/Illumination/AmbientOcclusion/AoShading.h"
#include "Rendering/Illumination/None/UnshadedShading.h"
#include "Rendering/Illumination/Phong/BlinnPhongShading.h"
#include "Rendering/Illumination/ShMaterials/ShmShading.h"
#include "Rendering/Illumination/ShadowVolume/LightVolumeShading.h"
#include "Rendering/Illumination/SphericalHarmonicLighting/ShShading.h"

#define TV_SHADING_POLICIES(X)                                                                     \
  X(UnshadedShading<true>)                                                                         \
  X(UnshadedShading<false>)                                                                        \
  X(BlinnPhongCachedNormals)                                                                       \
  X(BlinnPhongShading<UnitLight>)                                                                  \
  X(LightVolumeShading)                                                                            \
  X(ShShading)                                                                                     \
  X(AoShading)                                                                                     \
  X(ShmShading)
