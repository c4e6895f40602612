#pragma once
/// The reference image of a request: view rays marched with ReferenceSettings::viewStepMm
/// (trilinear, the TF's opacity per mm corrected per step, front to back, stopped at 0.999
/// accumulated opacity: the rest weighs at most 1e-3), each sample's colour times the
/// reference light factor of ReferenceLighting.h (Blinn-Phong models: the factor scales the
/// light reaching the sample, as their volumes and buffers do; the one view direction per
/// frame of the models). Rows in parallel (TBB); each sample's random numbers come from
/// (seed, pixel, sample), so the image is the same for any thread count.
#include "Core/Progress.h"
#include "Rendering/Reference/ReferenceLighting.h"
#include "Rendering/RenderResult.h"

namespace tv::reference {

/// Polls `progress` once per image row; throws tv::Cancelled.
RenderResult renderReference(const RenderRequest& request, const ReferenceSettings& settings = {},
                             ProgressReporter& progress = silentProgress());

/// Root mean square difference over linear premultiplied RGB of two images of one size.
double rmse(const RenderResult& a, const RenderResult& b);

/// A reference with its error estimate: two independent images of N directions each (other
/// seeds), averaged. Monte Carlo noise is independent between them, so the mean's own noise
/// is RMSE(A, B) / 2 (each image's noise is RMSE(A, B) / sqrt 2, the mean of two halves it by
/// sqrt 2) - one image's worth of extra work, where N against 4N cost five. With
/// `targetNoise`, N doubles (the new pair at the new N, averaged with the old by directions)
/// until the estimate is below it or `maxDirections` is reached. A model whose light needs no
/// random directions (LightIntegral::One, LightRay) renders once, noise 0. (The view and visibility steps add
/// a bias this does not see: halve them to check it; the tests and bench state both.)
struct ConvergenceEstimate {
  RenderResult image;         ///< the mean of all images: the reference to use
  double differenceRmse = 0;  ///< RMSE(A, B) of the last pair
  double noiseRmse = 0;       ///< the estimated noise of `image`
  int directions = 0;         ///< directions per point in `image`, all pairs together
};
ConvergenceEstimate convergedReference(const RenderRequest& request, const ReferenceSettings& settings = {},
                                       ProgressReporter& progress = silentProgress());

} // namespace tv::reference
