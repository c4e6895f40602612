#pragma once
/// Small synthetic scenes whose occlusion is known in shape, for the DAO tests and
/// `bench accuracy --truth`: 1 mm voxels, values 0 (air) to 100 (material) with a smooth
/// (tanh, 1 mm) edge, and one TF for all (opacity 0 below 40, 1 per mm from 60 up).
#include "Rendering/RenderRequest.h"

#include <string>
#include <vector>

namespace tv::reference {

struct AnalyticScene {
  std::string name;
  ImageF volume;
  /// What a test or the bench renders: volume set, TF, camera; size 96 x 96.
  RenderRequest request() const;
  glm::dvec3 centre() const; ///< index of the scene's feature (ball centre, pit centre)
};

/// A ball of radius 14 mm in a 48^3 box: convex, so the occlusion of its surface is the
/// same everywhere.
AnalyticScene smoothBall();
/// A 48 x 48 x 32 box whose lower 16 mm are material, with a hemispherical pit of radius
/// 7 mm in the middle of its top face: the pit sees less of the sky than the flat part.
AnalyticScene slabWithPit();

std::vector<AnalyticScene> analyticScenes();

/// The scenes' transfer function.
TransferFunction analyticTransferFunction();

} // namespace tv::reference
