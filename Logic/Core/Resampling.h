#pragma once
/// Resampling onto another grid through ITK's ResampleImageFilter. `outputToInput` maps a
/// point of the output grid (LPS mm) to the input image, exactly as ITK's resampler and a
/// registration's fixed->moving transform do, so a registration result can be passed as is.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Core/RigidTransform.h"

namespace tv {

/// Trilinear; outside the input gives `outside`. Cancellable through `progress`.
ImageF resampleLinear(const ImageF& input, const Geometry& outputGrid, const RigidTransform& outputToInput,
                      float outside = 0.0f, ProgressReporter& progress = silentProgress());
/// Nearest neighbour, for masks and labels.
ImageU8 resampleNearest(const ImageU8& input, const Geometry& outputGrid, const RigidTransform& outputToInput,
                        ProgressReporter& progress = silentProgress());

} // namespace tv
