#pragma once
/// The TumorComparison module's logic and its scripted API (no Qt): load a study, select
/// overlap regions, move the lens, render each view to an image, read the ring sizes. The
/// widgets call exactly these; the module tests call them without a mouse. The linked state
/// is read-only outside: the setters (LinkedState's and the study-dependent ones here) are
/// the only way in and hold every rule about it.
#include "Comparison/ChangeCloseup.h"
#include "Comparison/ChangeSurfaceCache.h"
#include "Comparison/ComparisonState.h"
#include "Comparison/EllipsoidDiagramRenderer.h"
#include "Comparison/LinkedState.h"
#include "Comparison/OverlapTable.h"
#include "Comparison/RingDiagram.h"
#include "Comparison/SliceImage.h"
#include "Comparison/TumorViewRenderer.h"
#include "Core/Image.h"
#include "Core/Progress.h"
#include "IO/StudyManifest.h"
#include "Rendering/EffectGraph.h"
#include "Slicing/DisplayVolume.h"
#include "Tumor/MinimumVolumeEllipsoid.h"
#include "Tumor/OverlapStatistics.h"

#include <optional>
#include <vector>

#include <memory>
#include <string>

namespace tv {

class TumorComparison : public LinkedState {
public:
  /// A series of the study besides the context (T2 and PET of both time points, the T1 of
  /// the second): the 2D views' other backgrounds and the hover readout.
  struct SeriesVolume {
    int timePoint = 0;
    int kind = SeriesT2; ///< SeriesKind
    DisplayVolume volume;
    RigidTransform fromReference; ///< reference (context) world -> the series' world
  };
  struct StudyData {
    ImageF context;
    ImageU8 index;
    std::optional<ValueWindow> contextWindow; ///< the reference T1's DICOM window, if it has one
    std::vector<SeriesVolume> series;
    std::optional<ImageU8> brainMask; ///< of the reference T1 (study.json "brain_mask")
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
  /// A study as readStudy gives it: the context, the index and the other series.
  void load(StudyData data);
  /// Adds (or replaces) a series of a time point (tests, synthetic scenes); after load().
  void addSeries(SeriesVolume series);
  /// The brain mask of the context (its grid); the TCV can restrict the context to it
  /// (setContextInBrain). Throws InputError when it is not on the context's grid.
  void setBrainMask(const ImageU8& mask);
  bool hasBrainMask() const { return brainContext_ != nullptr; }
  /// The TCV's context restricted to the brain mask: on only while the study has one
  /// (asking without one leaves it off).
  StateParts setContextInBrain(bool inBrain);
  /// The TCV's clipping (ContextClipMode): a half box along the patient axis (clipHalf) or
  /// the plane through the lens centre facing the camera. Before a study is loaded: none.
  StateParts setContextClip(ContextClipMode mode);
  /// Clips the context to one half of the volume: the half toward the patient's `side` (an
  /// LPS axis 0..2 and its sign, e.g. (2, +1) keeps the superior half removed) is cut away,
  /// on the voxel axis closest to that patient axis. `lpsAxis` < 0: no box clip.
  StateParts clipHalf(int lpsAxis, int sign);
  /// The loaded series of a time point and kind; the first time point's T1 is the context
  /// (returned as a SeriesVolume-less null: use context()). Null when not loaded.
  const SeriesVolume* series(int timePoint, int kind) const;
  bool loaded() const { return context_ != nullptr; }

  const ImageF& context() const { return *context_; }
  const ImageU8& index() const { return *index_; }
  const OverlapStatistics& statistics() const { return statistics_; }
  /// The ring of the shown time point, in the state's mode.
  RingDiagram ring(double radius = 1.0) const;
  /// The overlap table (OverlapTable.h) of the shown time point and mode; its edits are
  /// setRowVisible and setOpacity.
  std::vector<OverlapTableRow> overlapTable() const { return overlapTableRows(statistics_, state_); }
  /// Which overlap regions (by code) have voxels inside the lens, for the shown time point.
  std::array<bool, 8> regionsInLens() const;
  struct ComponentEllipsoid {
    Ellipsoid ellipsoid;
    int mask = 1; ///< 1 T1, 2 T2, 4 PET
  };
  /// Minimum-volume ellipsoids of the 26-connected components of each mask of the shown
  /// time point whose regions are (partly) selected: the ellipsoid diagram's content.
  /// Computed once per time point (on the calling thread: call from one thread).
  std::vector<ComponentEllipsoid> activeEllipsoids() const;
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
  EllipsoidDiagramRequest ellipsoidDiagramRequest(int width, int height) const;
  RenderResult renderEllipsoidDiagram(int width, int height, ProgressReporter& progress = silentProgress()) const;
  /// The caches of the context view (one context-view render at a time may use it).
  EffectGraph& graph() { return graph_; }
  /// Renders of the current state for callers that keep the image (CLI, Python, tests), the
  /// lens ring burnt in; `stepMm` as in the requests. The GUI's views render the requests
  /// and draw the ring over the last frame themselves, so a lens drag re-renders no context
  /// view (dependencies()).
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
  struct SeriesValue {
    std::string name; ///< "T1", "T2", "PET"
    float value = 0;  ///< NaN outside the series
    std::string unit; ///< "SUV", "Bq/ml" or "" (MR)
  };
  struct PointValue {
    float value = 0;
    int code = 0;
    std::vector<SeriesValue> series; ///< every loaded series of the shown time point (nearest voxel)
  };
  PointValue valueAt(const glm::dvec3& world) const;
  /// Window of the shown background's series kind in the 2D views (value lo..hi ->
  /// black..white; the T1's for PET over T1, whose PET has fusionWindow()); the T1's window
  /// also greys the TIC's plane. Each kind keeps its own window. Finite, hi > lo: a
  /// narrower one is refused, or clamped to the narrowest (hi = lo + 1e-6).
  StateParts setWindow(double lo, double hi, OutOfRange outside = OutOfRange::Refuse);
  double windowLo() const { return windows_[std::size_t(backgroundKind())].lo; }
  double windowHi() const { return windows_[std::size_t(backgroundKind())].hi; }
  ValueWindow window(int kind) const { return windows_[std::size_t(kind)]; }
  StateParts setWindow(int kind, ValueWindow window, OutOfRange outside = OutOfRange::Refuse);
  /// The PET's window when fused over the T1.
  ValueWindow fusionWindow() const { return windows_[SeriesPet]; }
  /// A preset (WindowPresets: brain, t2, pet-suv) for the shown background (pet-suv: the PET,
  /// also when fused). Throws InputError when it does not apply.
  StateParts applyWindowPreset(const std::string& name);
  /// The series kind whose window the background uses (T1 for PET over T1; T1 when the
  /// chosen series is not loaded).
  int backgroundKind() const;

private:
  std::unique_ptr<ImageF> context_;
  std::unique_ptr<ImageU8> index_;
  OverlapStatistics statistics_;
  std::array<VoxelBox, 2> boxes_;
  std::shared_ptr<ChangeSurfaceCache> changeCache_;
  /// Around the union of each time point's masks; filled on first use.
  mutable std::array<std::optional<std::vector<ComponentEllipsoid>>, 2> ellipsoids_;
  EffectGraph graph_;
  std::unique_ptr<ImageF> brainContext_; ///< the context masked by the brain mask
  std::array<ValueWindow, 3> windows_{}; ///< by SeriesKind
  std::vector<SeriesVolume> series_;
  /// The volume of a kind at the shown time point and its transform from the reference; the
  /// context for the first T1; null when not loaded.
  const ImageF* volumeOf(int kind, RigidTransform& fromReference) const;
};

} // namespace tv
