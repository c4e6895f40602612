#include "Rendering/TransferFunction.h"

#include "Core/Error.h"
#include "Core/Resources.h"
#include "Rendering/Illumination/ShMaterials/Material.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <cmath>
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

std::uint64_t TransferFunction::materialsFingerprint() const {
  std::uint64_t h = 1469598103934665603ULL;
  auto mixBytes = [&](const void* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ULL;
  };
  for (const Material& m : materials) {
    mixBytes(&m.lo, sizeof m.lo);
    mixBytes(&m.hi, sizeof m.hi);
    mixBytes(m.type.data(), m.type.size());
    for (const auto& [name, value] : m.parameters) {
      mixBytes(name.data(), name.size());
      mixBytes(&value, sizeof value);
    }
    mixBytes(m.medium.data(), m.medium.size());
    mixBytes("|", 1);
  }
  return h;
}

namespace {

std::string pointText(const char* list, std::size_t index, const nlohmann::json& point) {
  return std::string(list) + " point " + std::to_string(index + 1) + " " + point.dump();
}

/// A finite number of a point, or InputError naming the point.
double finiteOf(const nlohmann::json& value, const std::string& source, const std::string& point) {
  if (!value.is_number()) throw InputError(source, point + ": " + value.dump() + " is not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw InputError(source, point + ": not a finite number");
  return v;
}

/// Points must come in strictly increasing x: an unsorted list is a mistake the file's
/// author should see, and a repeated x makes the interpolation between them undefined.
template <typename Point>
void checkIncreasing(const std::vector<Point>& points, const nlohmann::json& list, const char* name, const std::string& source) {
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].x > points[i - 1].x))
      throw InputError(source, pointText(name, i, list[i]) + ": x must be greater than the previous point's " +
                                   nlohmann::json(points[i - 1].x).dump() + (points[i].x == points[i - 1].x ? " (duplicate x)" : " (unsorted)"));
}

/// The "materials" list: ranges and types are checked here, parameters' meanings and ranges
/// by the sh-materials model (ShMaterials/Material.cpp), which names the material.
std::vector<TransferFunction::Material> materialsFromJson(const nlohmann::json& list, const std::string& source) {
  if (!list.is_array()) throw InputError(source, "\"materials\" must be a list of {\"range\": [a, b], \"type\": ...}");
  std::vector<TransferFunction::Material> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& m = list[i];
    const std::string name = "material " + std::to_string(i + 1);
    if (!m.is_object() || !m.contains("range") || !m["range"].is_array() || m["range"].size() != 2 || !m.contains("type") ||
        !m["type"].is_string())
      throw InputError(source, name + ": needs \"range\": [a, b] and \"type\"");
    TransferFunction::Material material;
    material.lo = finiteOf(m["range"][0], source, name);
    material.hi = finiteOf(m["range"][1], source, name);
    if (!(material.hi > material.lo)) throw InputError(source, name + ": range must have b > a");
    material.type = m["type"].get<std::string>();
    if (material.type != "lambert" && material.type != "phong" && material.type != "ward" && material.type != "henyey-greenstein")
      throw InputError(source, name + ": type \"" + material.type + "\" is not lambert, phong, ward or henyey-greenstein");
    for (const auto& [key, value] : m.items()) {
      if (key == "range" || key == "type") continue;
      if (key == "medium") {
        if (!value.is_string()) throw InputError(source, name + ": \"medium\" must be a name");
        material.medium = value.get<std::string>();
      } else {
        material.parameters[key] = finiteOf(value, source, name + " " + key);
      }
    }
    try {
      checkMaterial(material); // parameters and medium, as the sh-materials model reads them
    } catch (const InputError& e) {
      throw InputError(source, name + ": " + e.problem());
    }
    out.push_back(material);
  }
  return out;
}

} // namespace

TransferFunction TransferFunction::fromJson(const std::string& text, const std::string& source) {
  TransferFunction tf;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("not a transfer function: ") + e.what());
  }
  if (!j.is_object() || !j.contains("opacity") || !j["opacity"].is_array() || (j.contains("color") && !j["color"].is_array()))
    throw InputError(source, "not a transfer function: {\"color\": [[x, r, g, b], ...], \"opacity\": [[x, a], ...]} expected");
  const nlohmann::json colors = j.value("color", nlohmann::json::array()), opacities = j["opacity"];
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const nlohmann::json& p = colors[i];
    const std::string point = pointText("colour", i, p);
    if (!p.is_array() || p.size() != 4) throw InputError(source, point + ": a colour point needs [x, r, g, b]");
    glm::dvec3 rgb;
    for (int c = 0; c < 3; ++c) {
      rgb[c] = finiteOf(p[std::size_t(c + 1)], source, point);
      if (rgb[c] < 0.0 || rgb[c] > 1.0) throw InputError(source, point + ": colour component outside [0, 1]");
    }
    tf.color.push_back({finiteOf(p[0], source, point), rgb});
  }
  for (std::size_t i = 0; i < opacities.size(); ++i) {
    const nlohmann::json& p = opacities[i];
    const std::string point = pointText("opacity", i, p);
    if (!p.is_array() || p.size() != 2) throw InputError(source, point + ": an opacity point needs [x, a]");
    const double a = finiteOf(p[1], source, point);
    if (a < 0.0 || a > 1.0) throw InputError(source, point + ": opacity outside [0, 1]");
    tf.opacity.push_back({finiteOf(p[0], source, point), a});
  }
  if (tf.opacity.empty()) throw InputError(source, "transfer function has no opacity points");
  checkIncreasing(tf.color, colors, "colour", source);
  checkIncreasing(tf.opacity, opacities, "opacity", source);
  if (j.contains("materials")) tf.materials = materialsFromJson(j["materials"], source);
  return tf;
}

std::string TransferFunction::toJson() const {
  nlohmann::json j;
  j["color"] = nlohmann::json::array();
  for (const ColorPoint& p : color) j["color"].push_back({p.x, p.rgb.r, p.rgb.g, p.rgb.b});
  j["opacity"] = nlohmann::json::array();
  for (const OpacityPoint& p : opacity) j["opacity"].push_back({p.x, p.alpha});
  // One point per line: presets stay readable and diff well.
  std::string out = "{\"color\": [";
  for (std::size_t i = 0; i < j["color"].size(); ++i) out += (i ? ",\n           " : "") + j["color"][i].dump();
  out += "],\n \"opacity\": [";
  for (std::size_t i = 0; i < j["opacity"].size(); ++i) out += (i ? ",\n             " : "") + j["opacity"][i].dump();
  if (materials.empty()) return out + "]}\n";
  out += "],\n \"materials\": [";
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    nlohmann::json o = {{"range", {m.lo, m.hi}}, {"type", m.type}};
    for (const auto& [name, value] : m.parameters) o[name] = value;
    if (!m.medium.empty()) o["medium"] = m.medium;
    out += (i ? ",\n               " : "") + o.dump();
  }
  return out + "]}\n";
}

TransferFunction TransferFunction::load(const std::string& presetOrPath) {
  std::string path = presetOrPath;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const std::string preset = resourcesFolder() + "/TransferFunctions/" + presetOrPath + ".json";
    if (!std::filesystem::exists(preset, ec)) throw InputError(presetOrPath, "no such transfer function file or preset");
    path = preset;
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), path);
}

std::vector<std::string> TransferFunction::presetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(resourcesFolder() + "/TransferFunctions", ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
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

TransparentStart::TransparentStart(std::initializer_list<const TransferFunctionTable*> tables) {
  if (tables.size() == 0) return;
  const TransferFunctionTable& first = **tables.begin();
  lo = first.lo;
  scale = first.scale;
  std::size_t zeros = first.entries.size();
  for (const TransferFunctionTable* t : tables) {
    std::size_t n = 0;
    while (n < std::min(zeros, t->entries.size()) && t->entries[n].a == 0.f) ++n;
    zeros = n;
  }
  // Positions t < zeros - 1 blend entries i and i + 1 <= zeros - 1 (t below 0 reads entry 0).
  if (zeros > 0) below = float(zeros) - 1.f;
}

} // namespace tv
