// tumorvis stats: `tumorvis stats --help` lists the options (declared below).
#include "Commands.h"

#include "IO/NiftiIO.h"
#include "Tumor/OverlapStatistics.h"
#include "Tumor/OverlapStatisticsJson.h"

#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {
const char* kMasks[3] = {"T1", "T2", "PET"};

struct StatsOptions {
  std::string index;
  bool json = false;
};

void declare(CLI::App& command, StatsOptions& o) {
  addPositional(command, "INDEX", o.index, "a tumor index (NIfTI)");
  addFlag(command, "--json", o.json, "JSON on stdout");
}

int run(const StatsOptions& o) {
  const OverlapStatistics stats = computeOverlapStatistics(
      readNiftiLabels(o.index, 63, "not a tumor index: its six bits are T1, T2, PET at two time points"));
  if (o.json) {
    std::cout << overlapStatisticsJson(stats).dump(2) << std::endl;
    return 0;
  }
  for (int tp = 0; tp < 2; ++tp) {
    const TimePointOverlap& t = stats.timePoints[std::size_t(tp)];
    std::printf("time point %d\n", tp + 1);
    for (int code = 1; code < 8; ++code)
      std::printf("  %-10s %8lld voxels %9.3f mL\n", overlapRegionName(code), (long long)t.regions[std::size_t(code)].voxels,
                  t.regions[std::size_t(code)].ml);
    for (int m = 0; m < 3; ++m)
      std::printf("  total %-4s %8lld voxels %9.3f mL\n", kMasks[m], (long long)t.masks[std::size_t(m)].voxels,
                  t.masks[std::size_t(m)].ml);
    std::printf("  union      %8lld voxels %9.3f mL\n", (long long)t.unionSize.voxels, t.unionSize.ml);
    std::printf("  Dice T1,T2 %.4f  T1,PET %.4f  T2,PET %.4f\n", t.diceT1T2, t.diceT1Pet, t.diceT2Pet);
  }
  std::printf("Dice between time points: T1 %.4f  T2 %.4f  PET %.4f\n", stats.diceBetweenTimePoints[0],
              stats.diceBetweenTimePoints[1], stats.diceBetweenTimePoints[2]);
  return 0;
}

} // namespace

void addStatsCommand(CommandTable& table) {
  table.add(table.top(), "stats",
            "per time point the seven exclusive overlap regions (voxels, mL), mask totals, union, Dice; Dice between time "
            "points",
            declare, run);
}

} // namespace tv::cli
