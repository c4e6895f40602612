#include "Comparison/TumorComparison.h"

#include "Core/Error.h"
#include "Core/MaskedVolume.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Rendering/FramingCamera.h"
#include "Tumor/Components.h"
#include "Tumor/StudyTumorIndex.h"

#include <algorithm>
#include <cmath>

namespace tv {

TumorComparison::StudyData TumorComparison::readStudy(const std::string& folder, const std::string& transformsFolder,
                                                      ProgressReporter& progress, const std::string& cacheFolder) {
  const StudyManifest study = readStudyManifest(folder);
  StudyTumorIndexOptions options;
  options.transformsFolder = transformsFolder;
  const bool cached = transformsFolder.empty() && hasStudyTransforms(study, cacheFolder);
  if (cached) options.transformsFolder = cacheFolder;
  StudyTumorIndex built = buildStudyTumorIndex(study, options, progress);
  if (transformsFolder.empty() && !cached && !cacheFolder.empty()) writeStudyTransforms(study, built, cacheFolder);
  StudyData data;
  const StudySeriesEntry& t1 = study.timePoints[0].series[SeriesT1];
  DisplayVolume context = loadDisplayVolume(t1.folder, t1.uid, progress);
  data.context = std::move(context.image);
  data.contextWindow = context.dicomWindow;
  data.index = std::move(built.index);
  if (!study.brainMask.empty()) data.brainMask = readNiftiMask(study.brainMask);
  // The other series for the 2D views: each stays on its own grid, sampled through its
  // reference-to-series transform (no resampling, no second copy).
  for (int tp = 0; tp < 2; ++tp)
    for (int kind = 0; kind < 3; ++kind) {
      if (tp == 0 && kind == SeriesT1) continue;
      const StudySeriesEntry& entry = study.timePoints[std::size_t(tp)].series[std::size_t(kind)];
      if (entry.folder.empty()) continue;
      data.series.push_back({tp, kind, loadDisplayVolume(entry.folder, entry.uid, progress),
                             built.referenceToSeries[std::size_t(kind + 3 * tp)]});
    }
  return data;
}

void TumorComparison::loadStudy(const std::string& folder, const std::string& transformsFolder, ProgressReporter& progress) {
  load(readStudy(folder, transformsFolder, progress)); // only now: a failure above keeps the old study
}

void TumorComparison::load(StudyData data) {
  load(std::move(data.context), std::move(data.index));
  if (data.contextWindow) windows_[SeriesT1] = *data.contextWindow;
  for (SeriesVolume& s : data.series) addSeries(std::move(s));
  if (data.brainMask) {
    setBrainMask(*data.brainMask);
    state_.contextInBrain = true; // a study with a brain mask opens on the brain
  }
}

StateParts TumorComparison::clipHalf(int lpsAxis, int sign) {
  glm::dvec3 lo(0.0), hi(1.0);
  if (lpsAxis >= 0 && lpsAxis <= 2 && context_) {
    const Geometry& g = context_->geometry;
    int closest = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(g.direction[a][lpsAxis]) > std::abs(g.direction[closest][lpsAxis])) closest = a;
    // Along that voxel axis, +index runs toward +LPS when the direction's component is positive.
    const bool removeHighIndices = (g.direction[closest][lpsAxis] > 0) == (sign > 0);
    if (removeHighIndices) hi[closest] = 0.5;
    else lo[closest] = 0.5;
  }
  if (lo == state_.clip.boxLo && hi == state_.clip.boxHi) return 0;
  state_.clip.boxLo = lo;
  state_.clip.boxHi = hi;
  return StatePart::ContextDisplay;
}

StateParts TumorComparison::setContextClip(ContextClipMode mode) {
  if (int(mode) < 0 || int(mode) > 5) throw InputError("context clip", "unknown clip mode " + std::to_string(int(mode)));
  if (!context_) mode = ContextClipMode::None;
  // The half toward each patient side: an LPS axis and its sign, by mode.
  static const int axis[6] = {-1, -1, 2, 0, 1, 0}, sign[6] = {0, 0, 1, 1, -1, -1};
  StateParts changed = clipHalf(axis[int(mode)], sign[int(mode)]);
  if (state_.clipMode != mode) changed |= StatePart::ContextDisplay;
  state_.clipMode = mode;
  return changed;
}

StateParts TumorComparison::setContextInBrain(bool inBrain) {
  const bool on = inBrain && hasBrainMask();
  if (state_.contextInBrain == on) return 0;
  state_.contextInBrain = on;
  return StatePart::ContextDisplay;
}

void TumorComparison::setBrainMask(const ImageU8& mask) {
  brainContext_ = std::make_unique<ImageF>(maskedVolume(*context_, mask));
  graph_ = EffectGraph(); // a new context volume for the caches
}

void TumorComparison::addSeries(SeriesVolume s) {
  if (s.kind < 0 || s.kind > 2 || s.timePoint < 0 || s.timePoint > 1)
    throw InputError("tumor comparison", "series of an unknown kind or time point");
  // The first series of a kind sets its window (the DICOM one, or its range / SUV 0..6).
  bool first = true;
  for (const SeriesVolume& o : series_) first &= o.kind != s.kind;
  if (first && s.kind != SeriesT1) windows_[std::size_t(s.kind)] = defaultWindow(s.volume);
  series_.erase(std::remove_if(series_.begin(), series_.end(), [&](const SeriesVolume& o) { return o.timePoint == s.timePoint && o.kind == s.kind; }),
                series_.end());
  series_.push_back(std::move(s));
}

const TumorComparison::SeriesVolume* TumorComparison::series(int timePoint, int kind) const {
  for (const SeriesVolume& s : series_)
    if (s.timePoint == timePoint && s.kind == kind) return &s;
  return nullptr;
}

const ImageF* TumorComparison::volumeOf(int kind, RigidTransform& fromReference) const {
  fromReference = RigidTransform();
  if (kind == SeriesT1 && state_.timePoint == 0) return context_.get();
  const SeriesVolume* s = series(state_.timePoint, kind);
  if (!s) return kind == SeriesT1 ? context_.get() : nullptr; // no second T1: the reference
  fromReference = s->fromReference;
  return &s->volume.image;
}

int TumorComparison::backgroundKind() const {
  RigidTransform unused;
  switch (state_.background) {
  case SliceBackground::T2: return volumeOf(SeriesT2, unused) ? SeriesT2 : SeriesT1;
  case SliceBackground::Pet: return volumeOf(SeriesPet, unused) ? SeriesPet : SeriesT1;
  default: return SeriesT1;
  }
}

StateParts TumorComparison::setWindow(int kind, ValueWindow w, OutOfRange outside) {
  if (kind < 0 || kind > 2) throw InputError("window", "unknown series kind");
  if (!std::isfinite(w.lo) || !std::isfinite(w.hi)) throw InputError("window", "needs finite values with hi > lo");
  if (!(w.hi > w.lo)) {
    if (outside == OutOfRange::Refuse) throw InputError("window", "needs finite values with hi > lo");
    w.hi = w.lo + 1e-6;
  }
  ValueWindow& current = windows_[std::size_t(kind)];
  if (current.lo == w.lo && current.hi == w.hi) return 0;
  current = w;
  return StatePart::SliceDisplay;
}

StateParts TumorComparison::applyWindowPreset(const std::string& name) {
  const int kind = name == "pet-suv" ? SeriesPet : backgroundKind();
  RigidTransform unused;
  const ImageF* volume = volumeOf(kind, unused);
  if (!volume) throw InputError("window preset " + name, "no PET loaded");
  const SeriesVolume* s = kind == SeriesT1 && state_.timePoint == 0 ? nullptr : series(state_.timePoint, kind);
  return setWindow(kind, windowPreset(name, *volume, s && s->volume.suv));
}

void TumorComparison::load(ImageF context, ImageU8 index) {
  if (context.geometry.size != index.geometry.size)
    throw InputError("tumor comparison", "the tumor index is not on the context volume's grid");
  context_ = std::make_unique<ImageF>(std::move(context));
  index_ = std::make_unique<ImageU8>(std::move(index));
  statistics_ = computeOverlapStatistics(*index_);
  for (int tp = 0; tp < 2; ++tp) boxes_[std::size_t(tp)] = boundingBoxOf(*index_, std::uint8_t(7 << (3 * tp)));
  ellipsoids_ = {};
  graph_ = EffectGraph();
  const ValueRange range = valueRange(*context_);
  // Window and TF from the data's range: the T1 presets are for 0..255 data, so scale them.
  windows_[SeriesT1] = {range.min, std::max(double(range.max), double(range.min) + 1e-6)};
  windows_[SeriesT2] = windows_[SeriesT1];
  windows_[SeriesPet] = {0, 6};
  series_.clear();
  brainContext_.reset();
  state_ = ComparisonState::allSelected();
  changeCache_ = std::make_shared<ChangeSurfaceCache>(index_.get());
  state_.changeMask = largestChangeMask(*index_);
  state_.contextTf = TransferFunction::load("t1-brain");
  // The T1 presets are for 0..255 data: other ranges get them scaled.
  if (range.min < -1 || range.max > 512 || range.max < 64) {
    const double scale = range.max > range.min ? (range.max - range.min) / 255.0 : 1.0;
    for (auto& p : state_.contextTf.color) p.x = range.min + p.x * scale;
    for (auto& p : state_.contextTf.opacity) p.x = range.min + p.x * scale;
  }
  const glm::dvec3 centre = unionCentre();
  state_.lensCentre = centre;
  state_.cursor = centre;
}

RingDiagram TumorComparison::ring(double radius) const {
  const TimePointOverlap& s = statistics_.timePoints[std::size_t(state_.timePoint)];
  return state_.overlapMode ? RingDiagram::overlaps(s, radius) : RingDiagram::masks(s, radius);
}

glm::dvec3 TumorComparison::unionCentre() const {
  const Geometry& g = index_->geometry;
  glm::dvec3 sum(0.0);
  double count = 0;
  const int shift = 3 * state_.timePoint;
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i)
        if ((index_->voxels[i + g.size[0] * (j + g.size[1] * k)] >> shift) & 7) {
          sum += glm::dvec3(double(i), double(j), double(k));
          count += 1;
        }
  return count > 0 ? g.indexToWorld(sum / count) : g.centre();
}

std::vector<TumorComparison::ComponentEllipsoid> TumorComparison::activeEllipsoids() const {
  auto& cached = ellipsoids_[std::size_t(state_.timePoint)];
  if (!cached) {
    cached.emplace();
    for (int m = 0; m < 3; ++m) {
      ImageU8 mask(index_->geometry, 0);
      const int bit = 1 << (m + 3 * state_.timePoint);
      for (std::size_t n = 0; n < mask.voxels.size(); ++n) mask.voxels[n] = (index_->voxels[n] & bit) ? 1 : 0;
      for (const Component& c : connectedComponents(mask)) cached->push_back({componentEllipsoid(c.voxels, index_->geometry), 1 << m});
    }
  }
  std::vector<ComponentEllipsoid> active;
  for (const ComponentEllipsoid& e : *cached) {
    bool selected = false;
    for (int code = 1; code < 8; ++code) selected |= (code & e.mask) && state_.selected[std::size_t(code)];
    if (selected) active.push_back(e);
  }
  return active;
}

std::array<bool, 8> TumorComparison::regionsInLens() const {
  std::array<bool, 8> inside{};
  const Geometry& g = index_->geometry;
  const glm::dvec3 c = g.worldToIndex(state_.lensCentre);
  const double r = state_.lensRadiusMm;
  glm::ivec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double reach = r / g.spacing[std::size_t(a)] + 1;
    lo[a] = std::max(0, int(std::floor(c[a] - reach)));
    hi[a] = std::min(int(g.size[std::size_t(a)]) - 1, int(std::ceil(c[a] + reach)));
  }
  const int shift = 3 * state_.timePoint;
  for (int k = lo.z; k <= hi.z; ++k)
    for (int j = lo.y; j <= hi.y; ++j)
      for (int i = lo.x; i <= hi.x; ++i) {
        const int code = (index_->voxels[std::size_t(i) + g.size[0] * (std::size_t(j) + g.size[1] * std::size_t(k))] >> shift) & 7;
        if (code && glm::length(g.indexToWorld(glm::dvec3(i, j, k)) - state_.lensCentre) <= r) inside[std::size_t(code)] = true;
      }
  return inside;
}

Camera TumorComparison::contextCamera() const {
  const Geometry& g = context_->geometry;
  return framingCamera(g, state_.azimuthDeg, state_.elevationDeg, state_.zoom);
}

Camera TumorComparison::closeupCamera() const {
  // Framing the lens with a margin: the closeup's orbit centre is the lens centre.
  const double radius = 1.3 * state_.lensRadiusMm;
  return Camera::orbit(state_.lensCentre, radius / std::sin(glm::radians(15.0)), state_.azimuthDeg, state_.elevationDeg);
}

ContextViewRequest TumorComparison::contextViewRequest(int width, int height, double stepMm) const {
  ContextViewRequest r;
  r.context = state_.contextInBrain && brainContext_ ? brainContext_.get() : context_.get();
  r.contextTf = state_.contextTf;
  r.clip = state_.clip;
  if (state_.clipMode == ContextClipMode::InFrontOfLens) {
    r.clip.plane = true;
    r.clip.planePoint = state_.lensCentre;
    r.clip.planeNormal = glm::normalize(contextCamera().eye - state_.lensCentre);
  }
  r.index = index_.get();
  r.timePoint = state_.timePoint;
  r.box = boxes_[std::size_t(state_.timePoint)];
  r.camera = contextCamera();
  r.width = width;
  r.height = height;
  if (stepMm > 0) r.stepMm = stepMm;
  return r;
}

CloseupRequest TumorComparison::closeupRequest(int width, int height, double stepMm) const {
  CloseupRequest r;
  r.index = index_.get();
  r.timePoint = state_.timePoint;
  r.selected = state_.selected;
  r.opacity = state_.opacity;
  r.overlapMode = state_.overlapMode;
  r.lensCentre = state_.lensCentre;
  r.lensRadiusMm = state_.lensRadiusMm;
  r.box = boxes_[std::size_t(state_.timePoint)];
  if (state_.showAxialPlane) {
    // The patient axial plane the axial 2D view shows (snapped to its slice grid).
    const PatientSliceGrid grid = patientSliceGrid(context_->geometry, SliceAxis::Axial, slicePoint());
    r.axialPlaneMm = grid.firstSlice + std::clamp(grid.sliceIndex(), 0, grid.sliceCount - 1) * grid.sliceStep;
    r.context = context_.get();
    r.windowLo = windows_[SeriesT1].lo;
    r.windowHi = windows_[SeriesT1].hi;
  }
  r.camera = closeupCamera();
  r.width = width;
  r.height = height;
  if (stepMm > 0) r.stepMm = stepMm;
  return r;
}

EllipsoidDiagramRequest TumorComparison::ellipsoidDiagramRequest(int width, int height) const {
  EllipsoidDiagramRequest r;
  for (const ComponentEllipsoid& e : activeEllipsoids())
    r.ellipsoids.push_back({e.ellipsoid, e.mask, defaultEllipsoidOpacity(e.mask) * state_.opacity[std::size_t(e.mask)]});
  r.lensCentre = state_.lensCentre;
  r.lensRadiusMm = state_.lensRadiusMm;
  r.camera = closeupCamera(); // synchronised with the TIC
  r.width = width;
  r.height = height;
  return r;
}

RenderResult TumorComparison::renderEllipsoidDiagram(int width, int height, ProgressReporter& progress) const {
  return tv::renderEllipsoidDiagram(ellipsoidDiagramRequest(width, height), progress);
}

RenderResult TumorComparison::renderContextView(int width, int height, double stepMm, ProgressReporter& progress) {
  const ContextViewRequest r = contextViewRequest(width, height, stepMm);
  RenderResult result = tv::renderContextView(r, graph_, progress);
  drawLensRing(result, r.camera, state_.lensCentre, state_.lensRadiusMm);
  return result;
}

CloseupResult TumorComparison::renderCloseup(int width, int height, double stepMm, ProgressReporter& progress) {
  const CloseupRequest r = closeupRequest(width, height, stepMm);
  CloseupResult result = tv::renderCloseup(r, progress);
  drawLensRing(result.image, r.camera, state_.lensCentre, state_.lensRadiusMm);
  return result;
}

TumorComparison::ChangeJob TumorComparison::changeJob(int width, int height) const {
  ChangeJob job;
  job.cache = changeCache_;
  job.mask = state_.changeMask;
  job.from = state_.changeFrom;
  job.to = state_.changeTo;
  ChangeCloseupRequest& r = job.request;
  r.camera = closeupCamera();
  r.width = width;
  r.height = height;
  r.lensCentre = state_.lensCentre;
  r.lensRadiusMm = state_.lensRadiusMm;
  r.arrows = state_.changeArrows;
  r.heightMap = state_.changeHeightMap;
  r.exaggeration = state_.changeExaggeration;
  r.skeleton = state_.changeSkeleton;
  return job;
}

std::shared_ptr<const ChangeSurface> TumorComparison::changeSurface() const {
  if (!changeCache_) throw InputError("change closeup", "no study loaded");
  return changeCache_->get(state_.changeMask, state_.changeFrom, state_.changeTo);
}

ChangeCloseupResult TumorComparison::ChangeJob::render(ProgressReporter& progress) const {
  if (!cache) throw InputError("change closeup", "no study loaded");
  ChangeCloseupRequest r = request;
  r.surface = cache->get(mask, from, to);
  return renderChangeCloseup(r, progress);
}

glm::ivec3 TumorComparison::slices() const { return slicesThrough(context_->geometry, slicePoint()); }

StateParts TumorComparison::setWindow(double lo, double hi, OutOfRange outside) {
  return setWindow(backgroundKind(), ValueWindow{lo, hi}, outside);
}

TumorComparison::PointValue TumorComparison::valueAt(const glm::dvec3& world) const {
  PointValue p{sampleAt(*context_, world, SliceInterpolation::Nearest), (labelAt(*index_, world) >> (3 * state_.timePoint)) & 7, {}};
  for (int kind = 0; kind < 3; ++kind) {
    RigidTransform fromReference;
    const ImageF* volume = volumeOf(kind, fromReference);
    if (!volume) continue;
    const SeriesVolume* s = volume == context_.get() ? nullptr : series(state_.timePoint, kind);
    p.series.push_back({seriesKindName(kind), sampleAt(*volume, world, SliceInterpolation::Nearest, fromReference), s ? s->volume.unit : ""});
  }
  return p;
}

SliceResult TumorComparison::renderSlice(SliceAxis axis, bool annotate, int longSide) const {
  SliceRequest r;
  r.frame = &context_->geometry; // the plane covers the reference, whatever the background
  const int kind = backgroundKind();
  r.background = volumeOf(kind, r.backgroundTransform);
  if (state_.background == SliceBackground::PetOverT1) {
    r.fusion = volumeOf(SeriesPet, r.fusionTransform);
    r.fusionLo = windows_[SeriesPet].lo;
    r.fusionHi = windows_[SeriesPet].hi;
    r.fusionOpacity = state_.fusionOpacity;
  }
  r.index = index_.get();
  r.timePoint = state_.timePoint;
  r.axis = axis;
  r.through = slicePoint();
  r.longSide = longSide;
  r.interpolation = state_.nearestBackground ? SliceInterpolation::Nearest : SliceInterpolation::Linear;
  r.windowLo = windows_[std::size_t(kind)].lo;
  r.windowHi = windows_[std::size_t(kind)].hi;
  r.maskOpacity = state_.maskOpacity;
  r.maskContours = state_.maskContours;
  r.changeMask = state_.changeOutlines ? state_.changeMask : 0;
  r.lensCentre = state_.lensCentre;
  r.lensRadiusMm = state_.lensRadiusMm;
  r.annotate = annotate;
  return tv::renderSlice(r);
}

} // namespace tv
