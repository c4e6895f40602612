#pragma once
/// Rigid (6 degrees of freedom) multimodal registration with ITK v4: Mattes mutual
/// information, a multi-resolution pyramid with smoothing, centred (geometry)
/// initialisation, a regular-step gradient descent with physical-shift scales, optional
/// fixed mask, progress and cancel. The result maps fixed points to moving points (LPS),
/// as ITK and 3D Slicer read transform files.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Core/RigidTransform.h"

#include <string>
#include <vector>

namespace tv {

struct RigidRegistrationSettings {
  std::vector<unsigned> shrinkFactors{4, 2, 1};
  std::vector<double> smoothingSigmasMm{2.0, 1.0, 0.0};
  /// Random fixed-image samples per level (a count, so coarse levels are not starved).
  unsigned samplesPerLevel = 60000;
  unsigned histogramBins = 50;
  unsigned iterationsPerLevel = 200;
  double learningRate = 1.0;       ///< initial step, in mm of physical shift
  double minimumStepLength = 1e-4; ///< convergence, mm
  double relaxationFactor = 0.6;
  /// Gaussian sigma (mm) applied to the fixed image only, to match a blurrier moving
  /// modality (PET): mutual information between a sharp and a blurred image is biased
  /// by several tenths of a mm; matching resolutions removes most of it. 0 = off.
  double fixedResolutionMatchingMm = 0.0;
  /// Cubic B-spline interpolation of the moving image instead of linear: linear
  /// interpolation smooths by an amount that varies with the sub-voxel position, which
  /// biases mutual information toward grid-aligned positions (the interpolation
  /// artefact), worst for coarse moving images such as 2 mm PET.
  bool bsplineMovingInterpolation = false;
  unsigned randomSeed = 20261212;  ///< fixed: the same inputs give the same transform
  /// Minimum overlap of the moving image's box with the fixed box, as a fraction of the
  /// smaller box volume, before registration is attempted.
  double minimumOverlapFraction = 0.2;
};

struct RigidRegistrationResult {
  RigidTransform fixedToMoving;
  double metricValue = 0;   ///< final Mattes MI (negative; lower is better)
  unsigned iterations = 0;  ///< summed over levels
  double seconds = 0;
  std::vector<std::string> log; ///< one line per level
};

/// Throws InputError when the images cannot be registered (no overlap, a metric that
/// cannot be evaluated, no mutual information at the end), Cancelled when cancelled.
RigidRegistrationResult registerRigid(const ImageF& fixed, const ImageF& moving, const RigidRegistrationSettings& settings = {},
                                      ProgressReporter& progress = silentProgress(), const ImageU8* fixedMask = nullptr);

/// Mean and max distance (mm) between where `estimate` and `truth` map the given points:
/// the target registration error over those points.
struct TargetRegistrationError {
  double mean = 0, max = 0;
};
TargetRegistrationError targetRegistrationError(const RigidTransform& estimate, const RigidTransform& truth,
                                                const std::vector<glm::dvec3>& points);

} // namespace tv
