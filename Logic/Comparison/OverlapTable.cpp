#include "Comparison/OverlapTable.h"

#include "Core/Error.h"

namespace tv {

const char* overlapColourName(int code) {
  static const char* names[] = {"", "red", "green", "yellow", "blue", "magenta", "cyan", "white"};
  return names[code & 7];
}

std::vector<OverlapTableRow> overlapTableRows(const OverlapStatistics& statistics, const ComparisonState& state) {
  const TimePointOverlap& s = statistics.timePoints[std::size_t(state.timePoint & 1)];
  std::vector<OverlapTableRow> rows;
  const std::vector<int> codes = state.overlapMode ? std::vector<int>{1, 3, 2, 6, 4, 5, 7} : std::vector<int>{1, 2, 4};
  for (int code : codes) {
    OverlapTableRow row;
    row.code = code;
    row.name = overlapRegionName(code);
    row.colourName = overlapColourName(code);
    row.colour = overlapColour(code);
    row.size = state.overlapMode ? s.regions[std::size_t(code)] : s.masks[std::size_t(code == 1 ? 0 : code == 2 ? 1 : 2)];
    row.visible = state.selected[std::size_t(code)];
    row.opacity = state.opacity[std::size_t(code)];
    rows.push_back(row);
  }
  return rows;
}

void setRowVisible(ComparisonState& state, int code, bool visible) {
  if (code < 1 || code > 7) throw InputError("overlap table", "region code " + std::to_string(code) + " outside 1..7");
  if (state.overlapMode) {
    state.selected[std::size_t(code)] = visible;
    return;
  }
  if (code != 1 && code != 2 && code != 4) throw InputError("overlap table", "mask mode has the masks 1, 2 and 4, not " + std::to_string(code));
  for (int c = 1; c < 8; ++c)
    if (c & code) state.selected[std::size_t(c)] = visible;
}

} // namespace tv
