#pragma once
/// Transfer-function editor: the opacity curve as draggable points over the volume's value
/// histogram (counts on a log scale, so the few bright voxels of bone or fat stay visible next
/// to the air), the colour points as markers on the colour bar beneath, a preset list
/// (Resources/TransferFunctions) and Save, in the JSON `tumorvis render --tf FILE` reads.
/// The opacity axis is square-root scaled (opacity is per mm: the useful values are small).
///  - left drag an opacity point: moves it (between its neighbours, opacity 0..1);
///  - double click in the curve area: adds an opacity point there; right click on one removes
///    it (one always stays);
///  - colour bar: left drag a marker moves it; double click adds a point of the colour there,
///    double click on a marker picks its colour; right click removes it.
/// Used by the tumor context view (TumorComparison) and the IlluminationLab.
#include "Core/Image.h"
#include "Rendering/TransferFunction.h"

#include <QWidget>

#include <string>
#include <vector>

class QComboBox;

namespace tv {

class TransferFunctionEditor : public QWidget {
  Q_OBJECT
public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);
  /// The histogram (and the value axis: its range) of a volume.
  void setVolume(const ImageF& volume);
  /// The value axis (lo < hi).
  void setDomain(double lo, double hi);
  double domainLo() const { return lo_; }
  double domainHi() const { return hi_; }
  void setTransferFunction(const TransferFunction& tf);
  const TransferFunction& transferFunction() const { return tf_; }
  /// A preset name or a JSON file; false (and the reason) when it cannot be read.
  bool loadPreset(const std::string& presetOrPath, std::string* why = nullptr);
  /// Writes the TF as JSON (TransferFunction::toJson), atomically; throws InputError.
  void save(const std::string& path) const;
  /// The curve and colour-bar area (mouse events go there) and the widget positions of the
  /// points in it (tests, scripting).
  QWidget* canvas() const { return canvas_; }
  QPointF opacityPointPosition(int index) const;
  QPointF colorPointPosition(int index) const;
  /// Counts per bin over the domain.
  const std::vector<double>& histogram() const { return histogram_; }

signals:
  /// After every edit (each step of a drag).
  void transferFunctionChanged();

private:
  friend class TransferFunctionCanvas;
  QRectF curveRect() const;
  QRectF colorBarRect() const;
  double valueAtX(double x) const;
  double xOfValue(double v) const;
  double alphaAtY(double y) const;
  double yOfAlpha(double a) const;
  void edited();
  QWidget* canvas_;
  QComboBox* presets_;
  TransferFunction tf_;
  double lo_ = 0, hi_ = 255;
  std::vector<double> histogram_;
};

} // namespace tv
