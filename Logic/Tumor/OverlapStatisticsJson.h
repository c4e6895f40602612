#pragma once
/// The JSON form of overlap statistics: what `tumorvis stats --json` prints and what the
/// Python module's TumorIndex.statistics() returns, from one function.
///   {"timepoints": [{"regions": {NAME: {"voxels", "ml"}}, "masks": {"T1"|"T2"|"PET": ...},
///                    "union": ..., "dice": {"T1,T2", "T1,PET", "T2,PET"}}] x 2,
///    "dice_between_timepoints": {"T1", "T2", "PET"}}      (undefined Dice: null)
#include "Tumor/OverlapStatistics.h"

#include <nlohmann/json.hpp>

namespace tv {

nlohmann::json overlapStatisticsJson(const OverlapStatistics& statistics);

} // namespace tv
