#include "Comparison/TumorComparison.h"

#include "Core/Error.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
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
  const StudySeriesEntry& t1 = study.timePoints[0].series[SeriesT1];
  ImageF context = loadVolume(describeVolumes(t1.folder, progress), t1.uid, progress);
  return {std::move(context), std::move(built.index)};
}

void TumorComparison::loadStudy(const std::string& folder, const std::string& transformsFolder, ProgressReporter& progress) {
  StudyData data = readStudy(folder, transformsFolder, progress);
  load(std::move(data.context), std::move(data.index)); // only now: a failure above keeps the old study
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
  windowLo_ = range.min;
  windowHi_ = range.max;
  contextTf_ = TransferFunction::load("t1-brain");
  const double scale = range.max > range.min ? (range.max - range.min) / 255.0 : 1.0;
  for (auto& p : contextTf_.color) p.x = range.min + p.x * scale;
  for (auto& p : contextTf_.opacity) p.x = range.min + p.x * scale;
  state_ = ComparisonState::allSelected();
  changeCache_ = std::make_shared<ChangeSurfaceCache>(index_.get());
  state_.changeMask = largestChangeMask(*index_);
  const glm::dvec3 centre = unionCentre();
  state_.lensCentre = centre;
  state_.cursor = centre;
}

RingDiagram TumorComparison::ring(double radius) const {
  const TimePointOverlap& s = statistics_.timePoints[std::size_t(state_.timePoint)];
  return state_.overlapMode ? RingDiagram::overlaps(s, radius) : RingDiagram::masks(s, radius);
}

void TumorComparison::toggleRegion(int code) {
  if (code < 1 || code > 7) throw InputError("tumor comparison", "overlap region code " + std::to_string(code) + " outside 1..7");
  state_.selected[std::size_t(code)] = !state_.selected[std::size_t(code)];
}

void TumorComparison::setOpacity(int code, double opacity) {
  if (code < 1 || code > 7) throw InputError("tumor comparison", "overlap region code " + std::to_string(code) + " outside 1..7");
  if (!(opacity >= 0 && opacity <= 1)) throw InputError("tumor comparison", "opacity must be in 0..1");
  state_.opacity[std::size_t(code)] = opacity;
}

void TumorComparison::setLens(const glm::dvec3& centre, double radiusMm) {
  if (!(radiusMm > 0) || !std::isfinite(radiusMm)) throw InputError("tumor comparison", "lens radius must be a positive number of mm");
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !std::isfinite(centre.z))
    throw InputError("tumor comparison", "lens centre must be a finite point (mm)");
  state_.lensCentre = centre;
  state_.lensRadiusMm = radiusMm;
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
  const glm::dvec3 centre = count > 0 ? sum / count : glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5;
  return g.indexToWorld(centre);
}

std::vector<TumorComparison::ComponentEllipsoid> TumorComparison::activeEllipsoids() {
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
  const glm::dvec3 centre = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  const double radius = 0.5 * glm::length(g.extent());
  return Camera::orbit(centre, radius / std::sin(glm::radians(15.0)) / std::max(state_.zoom, 1e-3), state_.azimuthDeg, state_.elevationDeg);
}

Camera TumorComparison::closeupCamera() const {
  // Framing the lens with a margin: the closeup's orbit centre is the lens centre.
  const double radius = 1.3 * state_.lensRadiusMm;
  return Camera::orbit(state_.lensCentre, radius / std::sin(glm::radians(15.0)), state_.azimuthDeg, state_.elevationDeg);
}

ContextViewRequest TumorComparison::contextViewRequest(int width, int height, double stepMm) const {
  ContextViewRequest r;
  r.context = context_.get();
  r.contextTf = contextTf_;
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
    r.axialPlane = slices().z;
    r.context = context_.get();
    r.windowLo = windowLo_;
    r.windowHi = windowHi_;
  }
  r.camera = closeupCamera();
  r.width = width;
  r.height = height;
  if (stepMm > 0) r.stepMm = stepMm;
  return r;
}

EllipsoidDiagramRequest TumorComparison::ellipsoidDiagramRequest(int width, int height) {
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

RenderResult TumorComparison::renderEllipsoidDiagram(int width, int height, ProgressReporter& progress) {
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

void TumorComparison::setWindow(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) throw InputError("window", "needs finite values with hi > lo");
  windowLo_ = lo;
  windowHi_ = hi;
}

TumorComparison::PointValue TumorComparison::valueAt(const glm::dvec3& world) const {
  return {sampleAt(*context_, world, SliceInterpolation::Nearest), (labelAt(*index_, world) >> (3 * state_.timePoint)) & 7};
}

SliceResult TumorComparison::renderSlice(SliceAxis axis, bool annotate, int longSide) const {
  SliceRequest r;
  r.background = context_.get();
  r.index = index_.get();
  r.timePoint = state_.timePoint;
  r.axis = axis;
  r.through = slicePoint();
  r.longSide = longSide;
  r.windowLo = windowLo_;
  r.windowHi = windowHi_;
  r.lensCentre = state_.lensCentre;
  r.lensRadiusMm = state_.lensRadiusMm;
  r.annotate = annotate;
  return tv::renderSlice(r);
}

} // namespace tv
