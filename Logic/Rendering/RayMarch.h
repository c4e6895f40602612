#pragma once
/// The one ray-march core every CPU ray loop runs on (the ray caster's models, the tumor
/// context view, the tumor intersection closeup): samples along a ray's span in index space,
/// empty-space leaping by brick regions, and per-sample work split into three compile-time
/// policies (thesis 2.3, eq. 2.7 and 2.9):
///   classify(q, t, length, wholeStep, sample) -> false when the sample adds nothing (air),
///   shade(sample, q)                          -> the sample's straight colour,
///   composite(rgb, sample, t, length)         -> true when the ray is done (early termination);
/// q is the sample's index-space point, [t, t + length) its segment of the ray (mm).
/// A policy that is an empty struct costs nothing; the loop is instantiated per combination,
/// so the per-sample code carries no tests of frame constants (a GPU port maps each policy
/// to a specialisation constant or a shader variant, docs/gpu-backend.md).
///
/// Sample k stands for the segment [enter + k step, + step) and is taken at its middle;
/// samples 0 .. whole-1 are whole steps; sample `whole`, when it starts before the exit, is
/// shortened to the exit so slabs integrate exactly for any step. Positions come from k (one
/// float multiply-add per axis, no accumulated error), so leaping over empty space leaves the
/// remaining samples exactly where they would be without it: leaping changes no pixel.
#include "Core/Inline.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/RayBox.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>

namespace tv {

/// One ray's march in a volume's index space: q(t) = origin + t direction, t in mm.
struct MarchRay {
  glm::dvec3 origin{0.0}, direction{0.0};
  glm::dvec3 inverse{0.0}; ///< 1 / direction per axis, 0 where 0 (RayBox.h's `reciprocal`)
  double enter = 0, exit = -1; ///< the span sampled; empty when exit <= enter
  double step = 0.5;
  bool empty() const { return !(exit > enter); }
};

/// Calls `sample(q, t, length, wholeStep)` for every sample of the ray in order, skipping
/// samples in bricks `bricks` classifies empty (no classes: none skipped), until it returns
/// true. Returns whether it did (the ray ended early).
template <typename Sample>
TV_INLINE bool marchSamples(const MarchRay& m, const BrickLookup& bricks, Sample&& sample) {
  if (m.empty()) return false;
  const double step = m.step, inverseStep = 1.0 / step;
  SampleLeaper leap(bricks, m.origin, m.inverse, m.enter, m.exit, step);
  auto isWhole = [&](std::int64_t k) { return m.exit - (m.enter + double(k) * step) >= step; };
  std::int64_t whole = std::int64_t((m.exit - m.enter) * inverseStep);
  while (whole > 0 && !isWhole(whole - 1)) --whole;
  while (isWhole(whole)) ++whole;
  const bool shortened = m.enter + double(whole) * step < m.exit;
  const glm::vec3 firstSample(m.origin + m.direction * (m.enter + 0.5 * step)), stride(m.direction * step);
  // A region at a time: empty ones are leaped over, visible ones sampled in a tight loop.
  std::int64_t k = 0, visibleUntil = 0;
  while (k < whole) {
    const SampleLeaper::Span region = leap.span(k, firstSample + stride * float(k));
    if (region.empty) {
      k = region.next;
      continue;
    }
    visibleUntil = region.next;
    const std::int64_t end = std::min(region.next, whole);
    for (; k < end; ++k)
      if (sample(firstSample + stride * float(k), m.enter + double(k) * step, step, true)) return true;
  }
  if (shortened && k == whole) {
    const double t = m.enter + double(k) * step, length = m.exit - t;
    const glm::vec3 q(m.origin + m.direction * (t + 0.5 * length));
    if (k < visibleUntil || !leap.span(k, q).empty) return sample(q, t, length, false);
  }
  return false;
}

/// The core: classify, shade and composite every sample of the ray (see the file comment).
/// The policies are taken by reference and keep their per-ray state (the accumulated colour,
/// counters) themselves.
template <typename Classify, typename Shade, typename Composite>
TV_INLINE bool marchRay(const MarchRay& m, const BrickLookup& bricks, Classify& classify, Shade& shade, Composite& composite) {
  return marchSamples(m, bricks, [&](const glm::vec3& q, double t, double length, bool wholeStep) TV_INLINE_LAMBDA {
    typename Classify::Sample s;
    if (!classify(q, t, length, wholeStep, s)) return false;
    return composite(shade(s, q), s, t, length);
  });
}

/// No bricks: every sample of the span is taken (volumes without empty-space structures).
inline const BrickLookup& noBricks() {
  static const BrickLookup none(nullptr, nullptr);
  return none;
}

} // namespace tv
