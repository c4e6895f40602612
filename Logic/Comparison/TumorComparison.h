#pragma once
/// The TumorComparison module's logic and its scripted API (no Qt): load a study, select
/// overlap regions, move the lens, render each view to an image, read the ring sizes. The
/// widgets call exactly these; the module tests call them without a mouse.
#include "Comparison/ComparisonState.h"
#include "Comparison/RingDiagram.h"
#include "Comparison/SliceImage.h"
#include "Comparison/TumorViewRenderer.h"
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Rendering/EffectGraph.h"
#include "Tumor/OverlapStatistics.h"

#include <memory>
#include <string>

namespace tv {

class TumorComparison {
public:
  /// Builds the tumor index of a study folder (study.json) and loads its reference T1.
  /// `transformsFolder`: reference-to-series transforms (e.g. from `tumorvis index
  /// --transforms-out`, or the sample study's truth/); empty: register every series.
  /// On error nothing changes (the previous study stays).
  void loadStudy(const std::string& folder, const std::string& transformsFolder = "", ProgressReporter& progress = silentProgress());
  /// A context volume and a tumor index on its grid (synthetic scenes, tests).
  void load(ImageF context, ImageU8 index);
  bool loaded() const { return context_ != nullptr; }

  ComparisonState& state() { return state_; }
  const ComparisonState& state() const { return state_; }
  const ImageF& context() const { return *context_; }
  const ImageU8& index() const { return *index_; }
  const OverlapStatistics& statistics() const { return statistics_; }
  /// The ring of the shown time point, in the state's mode.
  RingDiagram ring(double radius = 1.0) const;
  void toggleRegion(int code);
  void setLens(const glm::dvec3& centre, double radiusMm);
  /// Centre of mass of the union of the shown time point's masks (the initial lens centre).
  glm::dvec3 unionCentre() const;

  /// Cameras of the views: the TCV orbits the volume centre, the TIC the lens centre, with
  /// the state's shared orientation.
  Camera contextCamera() const;
  Camera closeupCamera() const;
  /// `stepMm` 0: the default (0.5 mm); larger while dragging.
  RenderResult renderContextView(int width, int height, double stepMm = 0, ProgressReporter& progress = silentProgress());
  CloseupResult renderCloseup(int width, int height, double stepMm = 0, ProgressReporter& progress = silentProgress());
  RgbImage renderSlice(SliceAxis axis) const;
  /// Slice indices (sagittal, coronal, axial) the 2D views show: through the cursor when
  /// valid, else through the lens centre.
  glm::ivec3 slices() const;

private:
  std::unique_ptr<ImageF> context_;
  std::unique_ptr<ImageU8> index_;
  OverlapStatistics statistics_;
  ComparisonState state_ = ComparisonState::allSelected();
  EffectGraph graph_;
  TransferFunction contextTf_;
  double windowLo_ = 0, windowHi_ = 1;
};

} // namespace tv
