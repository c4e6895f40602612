#include "BenchTable.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QTableWidget>

#include <algorithm>

namespace tv {

namespace {

class NumberItem : public QTableWidgetItem {
public:
  using QTableWidgetItem::QTableWidgetItem;
  bool operator<(const QTableWidgetItem& other) const override {
    return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
  }
};

QTableWidgetItem* sortable(double value, const QString& text) {
  auto* item = new NumberItem(text);
  item->setData(Qt::UserRole, value);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

} // namespace

QTableWidget* makeBenchTable() {
  auto* table = new QTableWidget(0, 7);
  table->setHorizontalHeaderLabels({"knob", "value", "frame ms", "build ms", "MB", "RMSE", "PSNR"});
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Sorting stays off (QTableWidget's own would re-sort by its indicator on every fill); a
  // click on a header sorts by that column, a second click reverses.
  QHeaderView* header = table->horizontalHeader();
  header->setSectionsClickable(true);
  header->setSortIndicatorShown(false);
  QObject::connect(header, &QHeaderView::sectionClicked, table, [table, header](int column) {
    const bool again = header->isSortIndicatorShown() && header->sortIndicatorSection() == column;
    const Qt::SortOrder order = again && header->sortIndicatorOrder() == Qt::AscendingOrder ? Qt::DescendingOrder : Qt::AscendingOrder;
    header->setSortIndicatorShown(true);
    header->setSortIndicator(column, order);
    table->sortItems(column, order);
  });
  return table;
}

void showBenchRows(QTableWidget* table, std::vector<bench::AccuracyRow> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const bench::AccuracyRow& a, const bench::AccuracyRow& b) {
    return a.timeMs != b.timeMs ? a.timeMs < b.timeMs : a.buildMs < b.buildMs;
  });
  table->horizontalHeader()->setSortIndicatorShown(false); // the cost order, until a header is clicked
  table->setRowCount(int(rows.size()));
  for (int row = 0; row < int(rows.size()); ++row) {
    const bench::AccuracyRow& r = rows[std::size_t(row)];
    table->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(r.knob)));
    table->setItem(row, 1, sortable(r.value, QString::number(r.value)));
    table->setItem(row, 2, sortable(r.timeMs, QString::number(r.timeMs, 'f', 1)));
    table->setItem(row, 3, sortable(r.buildMs, QString::number(r.buildMs, 'f', 0)));
    table->setItem(row, 4, sortable(r.memoryMb, QString::number(r.memoryMb, 'f', 1)));
    table->setItem(row, 5, sortable(r.rmse, QString::number(r.rmse, 'e', 2)));
    table->setItem(row, 6, sortable(r.psnr, QString::number(r.psnr, 'f', 1)));
  }
  table->resizeColumnsToContents();
  // As wide as every column: the side panel grows instead of cutting the error columns off.
  table->setMinimumWidth(table->horizontalHeader()->length() + 2 * table->frameWidth() + table->verticalScrollBar()->sizeHint().width());
}

} // namespace tv
