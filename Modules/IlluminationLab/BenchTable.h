#pragma once
/// The IlluminationLab's bench table: every column of the accuracy bench's rows (knob,
/// value, frame and build time, memory, RMSE, PSNR), rows sorted by cost (frame time, then
/// build time; a click on a header re-sorts numerically), columns sized to their contents
/// and the table as wide as its columns, so no column is cut off.
#include "Bench/AccuracyBench.h"

#include <vector>

class QTableWidget;

namespace tv {

QTableWidget* makeBenchTable();
void showBenchRows(QTableWidget* table, std::vector<bench::AccuracyRow> rows);

} // namespace tv
