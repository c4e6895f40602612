#pragma once
/// The accuracy bench as a picture that reads on its own: panels of RMSE (log, up) against
/// frame time and against build time (log ms, right) - RMSE against the same model's
/// converged setting, and, when the rows have it, against the brute-force truth in panels
/// of their own - with decade ticks and their values, axis labels with units, a legend of
/// the models (colour) and of each model's knobs (marker), and a title naming the volume,
/// the image size and the step. Drawn by hand: VTK's charts need an OpenGL context, and a
/// headless bench has none; text with Slicing/BitmapFont.
#include "Bench/AccuracyBench.h"

#include <string>

namespace tv::bench {

struct PlotCaption {
  std::string volume;  ///< e.g. the file name
  int width = 0, height = 0;
  double stepMm = 0;   ///< the sweep's default step
};

RgbImage accuracyPlot(const std::vector<AccuracyRow>& rows, const PlotCaption& caption);

} // namespace tv::bench
