#include "Fixtures/ImageBaseline.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

namespace tv::test {

ImageDifference imageDifference(const RgbImage& actual, const RgbImage& expected, int channelDifference) {
  ImageDifference out;
  if (actual.rgb.empty() || actual.rgb.size() != expected.rgb.size()) return out;
  double sum = 0;
  std::size_t differing = 0;
  for (std::size_t n = 0; n < actual.rgb.size(); ++n) {
    const int d = std::abs(int(actual.rgb[n]) - int(expected.rgb[n]));
    sum += d;
    differing += d > channelDifference;
    out.maxDifference = std::max(out.maxDifference, d);
  }
  out.meanDifference = sum / double(actual.rgb.size());
  out.differingFraction = double(differing) / double(actual.rgb.size());
  return out;
}

void expectMatchesBaseline(const RgbImage& image, const std::string& folder, const std::string& name) {
  const std::string base = folder + "/" + name;
  if (std::getenv("TUMORVIS_UPDATE_BASELINES")) {
    writePng(image, base + ".png");
    ADD_FAILURE() << base << ".png rewritten: review it, then run the test again without TUMORVIS_UPDATE_BASELINES";
    return;
  }
  std::ifstream in(base + ".json");
  ASSERT_TRUE(in) << base << ".json missing";
  const nlohmann::json tolerance = nlohmann::json::parse(in);
  const RgbImage expected = readPng(base + ".png");
  ASSERT_EQ(image.width, expected.width) << name;
  ASSERT_EQ(image.height, expected.height) << name;
  const ImageDifference d = imageDifference(image, expected, tolerance.at("channel_difference").get<int>());
  EXPECT_LE(d.meanDifference, tolerance.at("mean_difference").get<double>()) << name << " (max difference " << d.maxDifference << ")";
  EXPECT_LE(d.differingFraction, tolerance.at("differing_fraction").get<double>()) << name << " (max difference " << d.maxDifference << ")";
}

} // namespace tv::test
