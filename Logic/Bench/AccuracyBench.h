#pragma once
/// What accuracy costs: for each illumination model and each of its quality knobs, a fixed
/// scene rendered at a sweep of settings, each image compared with a converged reference of
/// the same model (tiny step, no early termination). Rows report time and error side by
/// side. Later models add their knobs in AccuracyBench.cpp.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/PngIO.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace tv {
struct RenderRequest;
struct RenderResult;
} // namespace tv

namespace tv::bench {

struct AccuracyRow {
  std::string model, knob;
  double value = 0;
  double timeMs = 0;  ///< median frame time over `repeats` frames, auxiliary structures cached
  double buildMs = 0; ///< auxiliary structures of the first frame
  double memoryMb = 0; ///< cached auxiliary structures plus the model's per-frame buffers
  double rmse = 0, psnr = 0; ///< over linear premultiplied RGB in [0, 1]
  double truthRmse = std::numeric_limits<double>::quiet_NaN(); ///< against the reference renderer (AccuracyTruth.h), when asked
};

struct AccuracySettings {
  int width = 128, height = 128;
  int repeats = 3;
  double referenceStepMm = 0.05;
  std::vector<std::string> models; ///< empty: every model
  /// When set, each row's image is also measured against the truth (AccuracyTruth.h).
  std::function<double(const RenderRequest&, const RenderResult&)> againstTruth;
};

/// Every render polls `progress`: Ctrl-C or SIGTERM stops the bench (tv::Cancelled).
std::vector<AccuracyRow> runAccuracyBench(const ImageF& volume, const AccuracySettings& settings = {},
                                          ProgressReporter& progress = silentProgress());

std::string accuracyCsv(const std::vector<AccuracyRow>& rows);

} // namespace tv::bench
