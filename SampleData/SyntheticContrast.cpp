#include "SyntheticContrast.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace tv::sample {

namespace {

double piecewiseLinear(double x, const std::pair<double, double>* points, int count) {
  if (x <= points[0].first) return points[0].second;
  for (int i = 1; i < count; ++i)
    if (x <= points[i].first) {
      const double t = (x - points[i - 1].first) / (points[i].first - points[i - 1].first);
      return points[i - 1].second + t * (points[i].second - points[i - 1].second);
    }
  return points[count - 1].second;
}

/// 1 well inside (level <= 1 - width), 0 outside (level >= 1 + width), smooth between.
double softInside(double level, double width) {
  const double t = std::clamp((1.0 + width - level) / (2.0 * width), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

} // namespace

double t2Signal(double t1, double edemaLevel) {
  static const std::pair<double, double> curve[] = {{0, 0},     {8, 30},    {30, 1600}, {60, 900},
                                                     {85, 800}, {115, 500}, {160, 700}, {255, 600}};
  const double tissue = piecewiseLinear(t1, curve, int(std::size(curve)));
  const double edema = softInside(edemaLevel, 0.08);
  return tissue * (1.0 - edema) + 1450.0 * edema;
}

double petSuv(double t1, double uptakeLevel) {
  double suv;
  if (t1 < 8) suv = 0.05;
  else if (t1 > 140) suv = 0.4;
  else suv = 0.7 + 0.5 * std::exp(-std::pow((t1 - 75.0) / 18.0, 2.0));
  return suv + 2.2 * softInside(uptakeLevel, 0.1);
}

} // namespace tv::sample
