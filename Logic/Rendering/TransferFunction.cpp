#include "Rendering/TransferFunction.h"

#include "Core/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tv {

namespace {

template <typename Point, typename Value, typename Get>
Value piecewise(const std::vector<Point>& points, double x, Get get, Value outside) {
  if (points.empty()) return outside;
  if (x <= points.front().x) return get(points.front());
  if (x >= points.back().x) return get(points.back());
  const auto it = std::upper_bound(points.begin(), points.end(), x, [](double v, const Point& p) { return v < p.x; });
  const Point& b = *it;
  const Point& a = *(it - 1);
  const double t = b.x > a.x ? (x - a.x) / (b.x - a.x) : 0.0;
  return get(a) * (1.0 - t) + get(b) * t;
}

} // namespace

glm::dvec3 TransferFunction::colorAt(double x) const {
  return piecewise(color, x, [](const ColorPoint& p) { return p.rgb; }, glm::dvec3(1.0));
}

double TransferFunction::opacityAt(double x) const {
  return piecewise(opacity, x, [](const OpacityPoint& p) { return p.alpha; }, 0.0);
}

double TransferFunction::maxOpacity(double lo, double hi) const {
  double best = std::max(opacityAt(lo), opacityAt(hi));
  for (const auto& p : opacity)
    if (p.x > lo && p.x < hi) best = std::max(best, p.alpha);
  return best;
}

std::uint64_t TransferFunction::fingerprint() const {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ULL;
  };
  for (const auto& p : color) {
    mix(p.x);
    mix(p.rgb.r);
    mix(p.rgb.g);
    mix(p.rgb.b);
  }
  mix(-1.0);
  for (const auto& p : opacity) {
    mix(p.x);
    mix(p.alpha);
  }
  return h;
}

TransferFunction TransferFunction::fromJson(const std::string& text, const std::string& source) {
  TransferFunction tf;
  try {
    const auto j = nlohmann::json::parse(text);
    for (const auto& p : j.at("color")) {
      if (p.size() != 4) throw InputError(source, "a colour point needs [x, r, g, b]");
      tf.color.push_back({p[0].get<double>(), glm::dvec3(p[1].get<double>(), p[2].get<double>(), p[3].get<double>())});
    }
    for (const auto& p : j.at("opacity")) {
      if (p.size() != 2) throw InputError(source, "an opacity point needs [x, a]");
      const double a = p[1].get<double>();
      if (!(a >= 0.0 && a <= 1.0)) throw InputError(source, "opacity " + std::to_string(a) + " outside [0, 1]");
      tf.opacity.push_back({p[0].get<double>(), a});
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("not a transfer function: ") + e.what());
  }
  if (tf.opacity.empty()) throw InputError(source, "transfer function has no opacity points");
  auto byX = [](const auto& a, const auto& b) { return a.x < b.x; };
  std::stable_sort(tf.color.begin(), tf.color.end(), byX);
  std::stable_sort(tf.opacity.begin(), tf.opacity.end(), byX);
  return tf;
}

TransferFunction TransferFunction::load(const std::string& presetOrPath) {
  std::string path = presetOrPath;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const std::string preset = std::string(TUMORVIS_RESOURCES_DIR) + "/TransferFunctions/" + presetOrPath + ".json";
    if (!std::filesystem::exists(preset, ec)) throw InputError(presetOrPath, "no such transfer function file or preset");
    path = preset;
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), path);
}

TransferFunctionTable TransferFunctionTable::build(const TransferFunction& tf, double lo, double hi, int size) {
  TransferFunctionTable t;
  if (!(hi > lo)) hi = lo + 1.0;
  t.lo = float(lo);
  t.scale = float((size - 1) / (hi - lo));
  t.entries.resize(std::size_t(size));
  for (int i = 0; i < size; ++i) {
    const double x = lo + (hi - lo) * i / (size - 1);
    t.entries[std::size_t(i)] = glm::vec4(glm::vec3(tf.colorAt(x)), float(tf.opacityAt(x)));
  }
  return t;
}

} // namespace tv
