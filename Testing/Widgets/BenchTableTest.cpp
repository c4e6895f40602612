// The IlluminationLab's bench table (issue 21): every column shown, rows by cost.
#include "BenchTable.h"

#include <QHeaderView>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <memory>

using namespace tv;

TEST(BenchTable, Shows_every_column_and_sorts_the_rows_by_frame_time_then_build_time) {
  std::unique_ptr<QTableWidget> table(makeBenchTable());
  std::vector<bench::AccuracyRow> rows(3);
  rows[0].knob = "slow", rows[0].timeMs = 300, rows[0].buildMs = 5, rows[0].rmse = 1e-3;
  rows[1].knob = "fast-but-builds", rows[1].timeMs = 100, rows[1].buildMs = 900, rows[1].rmse = 2e-2;
  rows[2].knob = "fast", rows[2].timeMs = 100, rows[2].buildMs = 10, rows[2].rmse = 5e-2;
  showBenchRows(table.get(), rows);
  ASSERT_EQ(table->rowCount(), 3);
  EXPECT_EQ(table->item(0, 0)->text(), "fast");
  EXPECT_EQ(table->item(1, 0)->text(), "fast-but-builds");
  EXPECT_EQ(table->item(2, 0)->text(), "slow");
  ASSERT_EQ(table->columnCount(), 7);
  EXPECT_EQ(table->horizontalHeaderItem(5)->text(), "RMSE");
  EXPECT_EQ(table->item(2, 5)->text(), "1.00e-03");
  // Wide enough for all columns: nothing is scrolled or cut off.
  EXPECT_GE(table->minimumWidth(), table->horizontalHeader()->length());
  EXPECT_EQ(table->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
  // A click on the RMSE header sorts numerically (1e-3 < 2e-2 < 5e-2, not as text).
  table->sortItems(5, Qt::AscendingOrder);
  EXPECT_EQ(table->item(0, 0)->text(), "slow");
  EXPECT_EQ(table->item(2, 0)->text(), "fast");
}
