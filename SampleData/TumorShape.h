#pragma once
/// Analytic tumor shapes of the sample study, defined in the anatomical reference space
/// (LPS mm of the time-point-1 T1): unions of irregular balls minus removed balls. Being
/// analytic, a mask can be drawn on any grid, and growth and shrinkage are known exactly.
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tv::sample {

/// A ball whose radius varies with direction: r(u) = radius * (1 + Σ a_k sin(f_k u·w_k + φ_k)).
struct IrregularBall {
  struct Term {
    glm::dvec3 axis{0.0, 0.0, 1.0};
    double frequency = 0.0;
    double phase = 0.0;
  };
  glm::dvec3 center{0.0};
  double radius = 1.0;
  double irregularity = 0.0; ///< amplitude sum, 0 = perfect ball
  std::vector<Term> terms;   ///< drawn once from the seed

  static IrregularBall create(const glm::dvec3& center, double radius, double irregularity, std::uint64_t seed);

  /// < 1 inside, 1 on the surface, > 1 outside (distance over the directional radius).
  double level(const glm::dvec3& p) const;
  bool contains(const glm::dvec3& p) const { return level(p) < 1.0; }
};

struct TumorShape {
  std::vector<IrregularBall> added;
  std::vector<IrregularBall> removed;
  bool contains(const glm::dvec3& p) const;
  /// Continuous level of the whole shape (< 1 inside), for soft intensity edges.
  double level(const glm::dvec3& p) const;
  /// Axis-aligned world box around the added balls (mm), for fast skipping.
  void bounds(glm::dvec3& lo, glm::dvec3& hi) const;
};

} // namespace tv::sample
