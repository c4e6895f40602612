#pragma once
/// What accuracy costs: for each illumination model and each of its quality knobs, a fixed
/// scene rendered at a sweep of settings, each image compared with a converged reference of
/// the same model (tiny step, no early termination). Rows report time and error side by
/// side. Later models add their knobs in AccuracyBench.cpp.
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/PngIO.h"

#include <string>
#include <vector>

namespace tv::bench {

struct AccuracyRow {
  std::string model, knob;
  double value = 0;
  double timeMs = 0;  ///< median frame time over `repeats` frames, auxiliary structures cached
  double buildMs = 0; ///< auxiliary structures of the first frame
  double memoryMb = 0; ///< cached auxiliary structures plus the model's per-frame buffers
  double rmse = 0, psnr = 0; ///< over linear premultiplied RGB in [0, 1]
};

struct AccuracySettings {
  int width = 128, height = 128;
  int repeats = 3;
  double referenceStepMm = 0.05;
  std::vector<std::string> models; ///< empty: every model
};

/// Every render polls `progress`: Ctrl-C or SIGTERM stops the bench (tv::Cancelled).
std::vector<AccuracyRow> runAccuracyBench(const ImageF& volume, const AccuracySettings& settings = {},
                                          ProgressReporter& progress = silentProgress());

std::string accuracyCsv(const std::vector<AccuracyRow>& rows);
/// Error (log) against time (log), one colour per model and knob, joined in sweep order.
RgbImage accuracyPlot(const std::vector<AccuracyRow>& rows, int width = 640, int height = 420);

} // namespace tv::bench
