#include "TumorShape.h"

#include "DeterministicRandom.h"

#include <algorithm>
#include <cmath>

namespace tv::sample {

IrregularBall IrregularBall::create(const glm::dvec3& center, double radius, double irregularity,
                                   std::uint64_t seed) {
  IrregularBall ball;
  ball.center = center;
  ball.radius = radius;
  ball.irregularity = irregularity;
  DeterministicRandom random(seed);
  for (int k = 0; k < 3 && irregularity > 0; ++k) {
    Term t;
    t.axis = glm::normalize(glm::dvec3(random.normal(), random.normal(), random.normal()));
    t.frequency = 3.0 * random.uniform(1.5, 3.5);
    t.phase = random.uniform(0.0, 6.283185307179586);
    ball.terms.push_back(t);
  }
  return ball;
}

double IrregularBall::level(const glm::dvec3& p) const {
  const glm::dvec3 d = p - center;
  const double distance = glm::length(d);
  if (distance < 1e-12) return 0.0;
  // Beyond the largest possible radius the modulation cannot bring p inside.
  if (distance > radius * (1.0 + irregularity) * 1.5) return distance / radius;
  const glm::dvec3 u = d / distance;
  double modulation = 1.0;
  for (const Term& t : terms)
    modulation += irregularity / double(terms.size()) * std::sin(t.frequency * glm::dot(u, t.axis) + t.phase);
  return distance / (radius * modulation);
}

bool TumorShape::contains(const glm::dvec3& p) const {
  bool inside = false;
  for (const auto& b : added)
    if (b.contains(p)) { inside = true; break; }
  if (!inside) return false;
  for (const auto& b : removed)
    if (b.contains(p)) return false;
  return true;
}

double TumorShape::level(const glm::dvec3& p) const {
  double best = 1e300;
  for (const auto& b : added) best = std::min(best, b.level(p));
  // Inside a removed ball (level r < 1) counts as outside at 2 - r: continuous at r = 1.
  for (const auto& b : removed) best = std::max(best, 2.0 - b.level(p));
  return best;
}

void TumorShape::bounds(glm::dvec3& lo, glm::dvec3& hi) const {
  lo = glm::dvec3(1e300);
  hi = glm::dvec3(-1e300);
  for (const auto& b : added) {
    const double reach = b.radius * (1.0 + b.irregularity) + 1.0;
    lo = glm::min(lo, b.center - reach);
    hi = glm::max(hi, b.center + reach);
  }
}

} // namespace tv::sample
