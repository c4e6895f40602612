#pragma once
/// The overlap visibility table (the experts' request, thesis 7.7) and the colour legend
/// every view shares, as plain data: the widgets draw these rows, the CLI and the tests read
/// them. One row per exclusive overlap region (7, overlap mode) or per mask (3, mask mode).
#include "Comparison/ComparisonState.h"
#include "Tumor/OverlapStatistics.h"

#include <string>
#include <vector>

namespace tv {

struct OverlapTableRow {
  int code = 0;          ///< overlap code 1..7, or the mask bit 1, 2, 4 in mask mode
  std::string name;      ///< "T1", "T1+T2", ..., as overlapRegionName
  std::string colourName; ///< "red", "yellow", ...: what the colour is called in the legend
  glm::vec3 colour{0.f}; ///< linear RGB, as every view draws it
  RegionSize size;       ///< the region's (mask's) size at the shown time point
  bool visible = true;   ///< drawn inside the lens (and its ellipsoids in the diagram)
  double opacity = 1;    ///< the slider, 0..1
};

/// The rows for the state's mode and time point, in the ring's order (overlap mode: T1,
/// T1+T2, T2, T2+PET, PET, T1+PET, then T1+T2+PET; mask mode: T1, T2, PET).
std::vector<OverlapTableRow> overlapTableRows(const OverlapStatistics& statistics, const ComparisonState& state);
/// The colour's name of an overlap code (1 red ... 7 white).
const char* overlapColourName(int code);
/// Sets a row's visibility: in overlap mode the region's selection; in mask mode every region
/// of that mask (so the mask's ellipsoids and its colour in the closeup follow).
void setRowVisible(ComparisonState& state, int code, bool visible);

} // namespace tv
