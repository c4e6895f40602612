#include "EllipsoidDiagramView.h"

#include <QPainter>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkClipPolyData.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphere.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cstdlib>
#include <cstring>

namespace tv {

double defaultEllipsoidOpacity(int mask) { return mask == 2 ? 0.3 : mask == 1 ? 0.5 : 0.6; }

bool ellipsoidRenderingAvailable() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

QImage renderEllipsoids(const EllipsoidScene& s) {
  if (!ellipsoidRenderingAvailable() || s.width < 1 || s.height < 1) return {};
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->SetUseDepthPeeling(true); // dual depth peeling where OpenGL supports it
  renderer->SetMaximumNumberOfPeels(12);
  renderer->SetOcclusionRatio(0.0);
  renderer->SetUseSSAO(true);
  renderer->SetSSAORadius(0.05 * std::max(1.0, s.lensRadiusMm));
  renderer->SetSSAOBias(0.01);
  renderer->SetSSAOKernelSize(32);
  renderer->SetAutomaticLightCreation(true); // a headlight
  vtkNew<vtkSphere> lens;
  lens->SetCenter(s.lensCentre.x, s.lensCentre.y, s.lensCentre.z);
  lens->SetRadius(std::max(1e-3, s.lensRadiusMm));
  for (std::size_t n = 0; n < s.ellipsoids.size(); ++n) {
    const Ellipsoid& e = s.ellipsoids[n].ellipsoid;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(32);
    // Unit sphere -> ellipsoid: scale by the radii along the axes, then move to the centre.
    vtkNew<vtkTransform> transform;
    double m[16] = {};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r * 4 + c] = e.axes[c][r] * e.radii[c];
      m[r * 4 + 3] = e.center[r];
    }
    m[15] = 1;
    transform->SetMatrix(m);
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(sphere->GetOutputPort());
    placed->SetTransform(transform);
    vtkNew<vtkClipPolyData> clip; // inside the lens: coloured; outside: grey
    clip->SetInputConnection(placed->GetOutputPort());
    clip->SetClipFunction(lens);
    clip->InsideOutOn();
    clip->GenerateClippedOutputOn();
    const glm::vec3 colour = overlapColour(s.ellipsoids[n].mask);
    const double opacity = n < s.opacity.size() ? s.opacity[n] : defaultEllipsoidOpacity(s.ellipsoids[n].mask);
    for (int part = 0; part < 2; ++part) {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(clip->GetOutputPort(part));
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      if (part == 0) actor->GetProperty()->SetColor(colour.r, colour.g, colour.b);
      else actor->GetProperty()->SetColor(0.55, 0.55, 0.55);
      actor->GetProperty()->SetOpacity(opacity);
      actor->GetProperty()->SetInterpolationToPhong();
      actor->GetProperty()->SetSpecular(0.3);
      actor->GetProperty()->SetSpecularPower(30);
      renderer->AddActor(actor);
    }
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(s.camera.eye.x, s.camera.eye.y, s.camera.eye.z);
  camera->SetFocalPoint(s.camera.target.x, s.camera.target.y, s.camera.target.z);
  camera->SetViewUp(s.camera.up.x, s.camera.up.y, s.camera.up.z);
  camera->SetViewAngle(s.camera.verticalFieldOfViewDeg);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetAlphaBitPlanes(1);
  window->SetMultiSamples(0);
  window->SetSize(s.width, s.height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(0, 0, s.width - 1, s.height - 1, 1, pixels);
  QImage image(s.width, s.height, QImage::Format_RGBA8888);
  for (int y = 0; y < s.height; ++y) // VTK's rows run bottom-up
    std::memcpy(image.scanLine(s.height - 1 - y), pixels->GetPointer(std::size_t(y) * std::size_t(s.width) * 4), std::size_t(s.width) * 4);
  return image.convertToFormat(QImage::Format_RGB888);
}

EllipsoidDiagramView::EllipsoidDiagramView(ComparisonStateModel& model, QWidget* parent) : QWidget(parent), model_(model) {
  setMinimumSize(120, 120);
  for (auto signal : {&ComparisonStateModel::studyChanged, &ComparisonStateModel::lensChanged, &ComparisonStateModel::cameraChanged,
                      &ComparisonStateModel::selectionChanged})
    connect(&model_, signal, this, &EllipsoidDiagramView::renderNow);
}

void EllipsoidDiagramView::renderNow() {
  if (!model_.module().loaded() || !isVisible()) return;
  EllipsoidScene scene;
  scene.ellipsoids = model_.module().activeEllipsoids();
  for (const auto& e : scene.ellipsoids) scene.opacity.push_back(defaultEllipsoidOpacity(e.mask));
  scene.lensCentre = model_.state().lensCentre;
  scene.lensRadiusMm = model_.state().lensRadiusMm;
  scene.camera = model_.module().closeupCamera(); // synchronised with the TIC
  scene.width = width();
  scene.height = height();
  image_ = renderEllipsoids(scene);
  update();
}

void EllipsoidDiagramView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (!image_.isNull()) {
    painter.drawImage(rect(), image_);
    return;
  }
  painter.setPen(Qt::lightGray);
  painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   ellipsoidRenderingAvailable() ? "no ellipsoids" : "the ellipsoid diagram needs OpenGL: an X display (or xvfb-run)");
}

void EllipsoidDiagramView::resizeEvent(QResizeEvent*) { renderNow(); }

} // namespace tv
