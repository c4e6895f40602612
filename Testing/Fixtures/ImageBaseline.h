#pragma once
/// The one image comparison of the test suite: an 8-bit RGB image against a baseline
/// PNG with its tolerance in a JSON file beside it, in one schema:
///   {"channel_difference": D, "differing_fraction": F, "mean_difference": M, "about": "..."}
/// — at most the fraction F of channel values may differ by more than D, and the mean
/// absolute channel difference may be at most M. "about" says how the baseline was made and
/// why the tolerance is what it is.
#include "IO/PngIO.h"

#include <string>

namespace tv::test {

struct ImageDifference {
  double meanDifference = 0;
  double differingFraction = 0; ///< of channel values beyond channel_difference
  int maxDifference = 0;
};

/// Differences of two images of one size (per channel value).
ImageDifference imageDifference(const RgbImage& actual, const RgbImage& expected, int channelDifference);

/// Compares `image` with `folder`/`name`.png under `folder`/`name`.json (gtest assertions).
/// With TUMORVIS_UPDATE_BASELINES set, writes the baseline instead and fails the test: an
/// image compared with itself proves nothing, so the update run says to review and rerun.
void expectMatchesBaseline(const RgbImage& image, const std::string& folder, const std::string& name);

} // namespace tv::test
