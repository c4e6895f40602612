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

/// The error estimate of a reference: RMSE between the image at `settings` and at four times
/// its directions with another seed. Monte Carlo noise falls as 1/sqrt(N) and the two runs are
/// independent, so RMSE(N, 4N)^2 = e_N^2 + e_N^2 / 4: the 4N image's own noise is about
/// RMSE(N, 4N) / sqrt(5). (The view and visibility steps add a bias this does not see: halve
/// them to check it; the tests and bench state both.)
struct ConvergenceEstimate {
  RenderResult image;         ///< at 4N directions: the reference to use
  double differenceRmse = 0;  ///< RMSE(N, 4N)
};
ConvergenceEstimate convergedReference(const RenderRequest& request, const ReferenceSettings& settings = {},
                                       ProgressReporter& progress = silentProgress());

} // namespace tv::reference
