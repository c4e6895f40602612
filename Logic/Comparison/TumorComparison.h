#pragma once
/// The TumorComparison module's logic and its scripted API (no Qt): load a study, select
/// overlap regions, move the lens, render each view to an image, read the ring sizes. The
/// widgets call exactly these; the module tests call them without a mouse.
#include "Comparison/ChangeCloseup.h"
#include "Comparison/ChangeSurfaceCache.h"
#include "Comparison/ComparisonState.h"
#include "Comparison/EllipsoidDiagramRenderer.h"
#include "Comparison/OverlapTable.h"
#include "Comparison/RingDiagram.h"
#include "Comparison/SliceImage.h"
#include "Comparison/TumorViewRenderer.h"
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Rendering/EffectGraph.h"
#include "Tumor/MinimumVolumeEllipsoid.h"
#include "Tumor/OverlapStatistics.h"

#include <optional>
#include <vector>

#include <memory>
#include <string>

namespace tv {

class TumorComparison {
public:
  struct StudyData {
    ImageF context;
    ImageU8 index;
  };
  /// The reference T1 and the tumor index of a study folder (study.json); see loadStudy.
  /// Touches no module: a worker thread may read while the views keep showing the old one.
  /// `cacheFolder`: where registered transforms are kept; when it already holds a complete
  /// set (and no `transformsFolder` is given) they are used instead of registering again.
  static StudyData readStudy(const std::string& folder, const std::string& transformsFolder = "",
                             ProgressReporter& progress = silentProgress(), const std::string& cacheFolder = "");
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
  /// The overlap table (OverlapTable.h) of the shown time point and mode, and its edits:
  /// a row's visibility (setRowVisible) and its opacity slider (0..1).
  std::vector<OverlapTableRow> overlapTable() const { return overlapTableRows(statistics_, state_); }
  void setRowVisible(int code, bool visible) { tv::setRowVisible(state_, code, visible); }
  void setOpacity(int code, double opacity);
  void setLens(const glm::dvec3& centre, double radiusMm);
  /// Which overlap regions (by code) have voxels inside the lens, for the shown time point.
  std::array<bool, 8> regionsInLens() const;
  struct ComponentEllipsoid {
    Ellipsoid ellipsoid;
    int mask = 1; ///< 1 T1, 2 T2, 4 PET
  };
  /// Minimum-volume ellipsoids of the 26-connected components of each mask of the shown
  /// time point whose regions are (partly) selected: the ellipsoid diagram's content.
  /// Computed once per time point.
  std::vector<ComponentEllipsoid> activeEllipsoids();
  /// Centre of mass of the union of the shown time point's masks (the initial lens centre).
  glm::dvec3 unionCentre() const;

  /// Cameras of the views: the TCV orbits the volume centre, the TIC the lens centre, with
  /// the state's shared orientation.
  Camera contextCamera() const;
  Camera closeupCamera() const;
  /// The requests of the two 3D views for the current state (plain data: a worker thread
  /// renders them while the state moves on). `stepMm` 0: the default (0.5 mm).
  ContextViewRequest contextViewRequest(int width, int height, double stepMm = 0) const;
  CloseupRequest closeupRequest(int width, int height, double stepMm = 0) const;
  /// The ellipsoid diagram of the current state (activeEllipsoids, each at its mask's default
  /// opacity times the table's slider of that mask's code 1, 2 or 4), with the closeup's camera.
  EllipsoidDiagramRequest ellipsoidDiagramRequest(int width, int height);
  RenderResult renderEllipsoidDiagram(int width, int height, ProgressReporter& progress = silentProgress());
  /// The caches of the context view (one context-view render at a time may use it).
  EffectGraph& graph() { return graph_; }
  /// Renders of the current state, with the lens ring drawn; larger steps while dragging.
  RenderResult renderContextView(int width, int height, double stepMm = 0, ProgressReporter& progress = silentProgress());
  CloseupResult renderCloseup(int width, int height, double stepMm = 0, ProgressReporter& progress = silentProgress());
  /// The change closeup of the state's change mask and pair, with the closeup's camera and
  /// lens. The request carries the surface cache: a worker builds the surface on first use
  /// (changeRequest does not build it) while the UI thread goes on.
  struct ChangeJob {
    std::shared_ptr<ChangeSurfaceCache> cache;
    int mask = 1, from = 0, to = 1;
    ChangeCloseupRequest request; ///< without its surface
    ChangeCloseupResult render(ProgressReporter& progress = silentProgress()) const;
  };
  ChangeJob changeJob(int width, int height) const;
  ChangeCloseupResult renderChange(int width, int height, ProgressReporter& progress = silentProgress()) const {
    return changeJob(width, height).render(progress);
  }
  /// The change surface of the state's selection (built on first use); InputError before a
  /// study is loaded.
  std::shared_ptr<const ChangeSurface> changeSurface() const;
  /// A 2D view along the patient axes through slicePoint(), in the current window;
  /// `annotate`: letters, position and scale bar burnt in (headless PNGs); `longSide` > 0:
  /// that many pixels on the longer side instead of the context's smallest spacing.
  SliceResult renderSlice(SliceAxis axis, bool annotate = false, int longSide = 0) const;
  /// The world point (LPS mm) the 2D views pass through: the cursor when valid, else the
  /// lens centre.
  glm::dvec3 slicePoint() const { return state_.cursorValid ? state_.cursor : state_.lensCentre; }
  /// The context voxel nearest to slicePoint() (i sagittal, j coronal, k axial; the TIC's
  /// axial plane is the context's k plane).
  glm::ivec3 slices() const;
  /// The value of the context voxel nearest to a world point (a stored value, as clinical
  /// readouts show) and the shown time point's overlap code there: the 2D views' hover
  /// readout. NaN and 0 outside the volume.
  struct PointValue {
    float value = 0;
    int code = 0;
  };
  PointValue valueAt(const glm::dvec3& world) const;
  /// Window of the grey context in the 2D views and the TIC's plane (value lo..hi -> black..white).
  void setWindow(double lo, double hi);
  double windowLo() const { return windowLo_; }
  double windowHi() const { return windowHi_; }

private:
  std::unique_ptr<ImageF> context_;
  std::unique_ptr<ImageU8> index_;
  OverlapStatistics statistics_;
  std::array<IndexBox, 2> boxes_;
  std::shared_ptr<ChangeSurfaceCache> changeCache_;
  std::array<std::optional<std::vector<ComponentEllipsoid>>, 2> ellipsoids_; ///< around the union of each time point's masks
  ComparisonState state_ = ComparisonState::allSelected();
  EffectGraph graph_;
  TransferFunction contextTf_;
  double windowLo_ = 0, windowHi_ = 1;
};

} // namespace tv
