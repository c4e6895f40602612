#pragma once
/// A random source that gives the same numbers on every platform: std::mt19937_64's output
/// is specified by the standard, its distributions are not, so we map its bits ourselves.
#include <cmath>
#include <cstdint>
#include <random>

namespace tv::sample {

class DeterministicRandom {
public:
  explicit DeterministicRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

private:
  std::mt19937_64 engine_;
};

} // namespace tv::sample
