#pragma once
/// The ellipsoid diagram (thesis figure 7.6): the minimum-volume ellipsoids of the active
/// components, rendered with VTK - order-independent transparency (dual depth peeling),
/// headlight Phong, SSAO - each ellipsoid in its mask's colour with its own opacity, the
/// parts outside the lens in grey, the camera that of the TIC. VTK renders off-screen into
/// an image this widget paints (so it runs wherever the Qt platform does, given an X display
/// for OpenGL; without one it says so).
#include "ComparisonStateModel.h"

#include <QImage>
#include <QWidget>

namespace tv {

struct EllipsoidScene {
  std::vector<TumorComparison::ComponentEllipsoid> ellipsoids;
  std::vector<double> opacity; ///< per ellipsoid
  glm::dvec3 lensCentre{0.0};
  double lensRadiusMm = 0;
  Camera camera;
  int width = 256, height = 256;
};

/// Renders the scene with VTK off-screen; an empty image when OpenGL is unavailable.
QImage renderEllipsoids(const EllipsoidScene& scene);
/// Opacity by mask: the large T2 masks the most transparent, so the others show through.
double defaultEllipsoidOpacity(int mask);
/// Whether VTK can open an OpenGL context here (an X display).
bool ellipsoidRenderingAvailable();

class EllipsoidDiagramView : public QWidget {
  Q_OBJECT
public:
  explicit EllipsoidDiagramView(ComparisonStateModel& model, QWidget* parent = nullptr);
  void renderNow();
  const QImage& image() const { return image_; }

protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;

private:
  ComparisonStateModel& model_;
  QImage image_;
};

} // namespace tv
