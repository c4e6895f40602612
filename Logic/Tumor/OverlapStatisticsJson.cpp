#include "Tumor/OverlapStatisticsJson.h"

#include <cmath>

namespace tv {

namespace {
nlohmann::json number(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }
nlohmann::json sizeJson(const RegionSize& s) { return {{"voxels", s.voxels}, {"ml", s.ml}}; }
const char* kMasks[3] = {"T1", "T2", "PET"};
} // namespace

nlohmann::json overlapStatisticsJson(const OverlapStatistics& stats) {
  nlohmann::json j;
  for (int tp = 0; tp < 2; ++tp) {
    const TimePointOverlap& t = stats.timePoints[std::size_t(tp)];
    nlohmann::json tj;
    for (int code = 1; code < 8; ++code) tj["regions"][overlapRegionName(code)] = sizeJson(t.regions[std::size_t(code)]);
    for (int m = 0; m < 3; ++m) tj["masks"][kMasks[m]] = sizeJson(t.masks[std::size_t(m)]);
    tj["union"] = sizeJson(t.unionSize);
    tj["dice"] = {{"T1,T2", number(t.diceT1T2)}, {"T1,PET", number(t.diceT1Pet)}, {"T2,PET", number(t.diceT2Pet)}};
    j["timepoints"].push_back(tj);
  }
  for (int m = 0; m < 3; ++m) j["dice_between_timepoints"][kMasks[m]] = number(stats.diceBetweenTimePoints[std::size_t(m)]);
  return j;
}

} // namespace tv
