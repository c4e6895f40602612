#pragma once
/// The overlap visibility table (thesis 7.7, the experts' request): one row per exclusive
/// overlap region (7) or, in mask mode, per mask (3), each with its colour swatch, name and
/// colour, size (mL and voxels) at the shown time point, a visibility checkbox and an
/// opacity slider. It edits the one linked state (ComparisonStateModel), so the closeup,
/// the ring selection and the ellipsoid diagram follow it together; the rows are Logic's
/// overlapTableRows.
#include "ComparisonStateModel.h"

#include <QWidget>

#include <array>

class QCheckBox;
class QGridLayout;
class QSlider;

namespace tv {

class OverlapTableWidget : public QWidget {
  Q_OBJECT
public:
  explicit OverlapTableWidget(ComparisonStateModel& model, QWidget* parent = nullptr);
  int rowCount() const { return rows_; }
  /// The row of a region code (mask bit in mask mode); nullptr when the mode has no such row.
  QCheckBox* visibility(int code) const { return checks_[std::size_t(code & 7)]; }
  QSlider* opacity(int code) const { return sliders_[std::size_t(code & 7)]; }

private:
  void rebuild();
  void sync();
  ComparisonStateModel& model_;
  QGridLayout* grid_;
  int rows_ = 0;
  std::array<QCheckBox*, 8> checks_{};
  std::array<QSlider*, 8> sliders_{};
};

} // namespace tv
