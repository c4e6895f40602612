#pragma once
/// 1D transfer function: piecewise-linear colour (linear RGB) and opacity over the scalar
/// value. Opacity is per 1 mm of ray (VTK's default scalar-opacity unit distance); the ray
/// caster corrects it for its actual step (Compositing.h).
/// JSON: {"color": [[x, r, g, b], ...], "opacity": [[x, a], ...]}, optionally with
/// "materials": [{"range": [a, b], "type": "lambert"|"phong"|"ward"|"henyey-greenstein", NAME: number | "medium": text}]
/// (the sh-materials model, Illumination/ShMaterials/Material.h says what each parameter means).
#include "Core/Inline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <initializer_list>
#include <limits>
#include <vector>

namespace tv {

struct TransferFunction {
  struct ColorPoint {
    double x;
    glm::dvec3 rgb;
  };
  struct OpacityPoint {
    double x;
    double alpha;
  };
  std::vector<ColorPoint> color;     ///< sorted by x
  std::vector<OpacityPoint> opacity; ///< sorted by x
  /// A material function assigned to the values in [lo, hi] (sh-materials): a type, numeric
  /// parameters by name, and an optional subsurface medium (a name of Jensen et al.'s table).
  struct Material {
    double lo = 0, hi = 0;
    std::string type;
    std::map<std::string, double> parameters;
    std::string medium;
  };
  std::vector<Material> materials; ///< not part of fingerprint(): see materialsFingerprint()

  glm::dvec3 colorAt(double x) const;
  double opacityAt(double x) const;
  /// Largest opacity over [lo, hi] (piecewise-linear: at the ends or a breakpoint inside).
  double maxOpacity(double lo, double hi) const;
  /// A hash of the points: the effect graph's cache key for everything the TF feeds.
  std::uint64_t fingerprint() const;
  /// A hash of the materials alone: a material change keeps everything fingerprint() keys.
  std::uint64_t materialsFingerprint() const;

  static TransferFunction fromJson(const std::string& text, const std::string& source);
  /// The JSON fromJson reads (and `render --tf FILE`): numbers written so that they read back
  /// exactly (shortest round-trip decimal).
  std::string toJson() const;
  /// A preset name (Resources/TransferFunctions/NAME.json) or a file path.
  static TransferFunction load(const std::string& presetOrPath);
  /// The names of the presets in Resources/TransferFunctions, sorted.
  static std::vector<std::string> presetNames();
};

/// The TF sampled into a table over [lo, hi], for the per-sample loop.
struct TransferFunctionTable {
  float lo = 0, scale = 1; ///< index = (x - lo) * scale
  std::vector<glm::vec4> entries; ///< rgb, alpha per mm
  static TransferFunctionTable build(const TransferFunction& tf, double lo, double hi, int size = 4096);
  TV_INLINE glm::vec4 lookup(float x) const { return View(*this).lookup(x); }

  /// The table's numbers held by value, for loops that look up many samples (no reloads
  /// through the vector).
  /// The blend of two entries runs 4-wide (GCC vector extensions; glm's vec4 is scalar code).
  struct View {
    typedef float Entry __attribute__((vector_size(16), aligned(4))); ///< a glm::vec4, unaligned
    const Entry* entries;
    float lo, scale, last;
    int lastLow, next; ///< the highest lower entry of a blend (count - 2, or 0), and 1 (0 for one entry)
    explicit View(const TransferFunctionTable& t)
        : entries(reinterpret_cast<const Entry*>(t.entries.data())), lo(t.lo), scale(t.scale), last(float(t.entries.size() - 1)),
          lastLow(t.entries.size() > 1 ? int(t.entries.size()) - 2 : 0), next(t.entries.size() > 1 ? 1 : 0) {}
    TV_INLINE glm::vec4 lookup(float x) const {
      // Clamped with min/max (NaN goes to 0); int, not size_t, conversions: single instructions.
      const float t = std::min(last, std::max(0.f, (x - lo) * scale));
      // At the top end the blend is entries[last - 1] x 0 + entries[last] x 1: the last entry.
      const int i = std::min(int(t), lastLow);
      const float f = t - float(i);
      const Entry v = entries[i] * (1.f - f) + entries[i + next] * f;
      return glm::vec4(v[0], v[1], v[2], v[3]);
    }
  };
};

/// The transparent start of a TF's tables: values whose every lookup, in each of the tables
/// (same range and size: a table and its step-corrected copies), blends two entries of zero
/// opacity. A sample there needs no lookup, and the test, before the lookup's loads, settles
/// its zero opacity early (ray casts of Colin27: a third of the interpolated samples have
/// zero opacity, most in this range). Default: no value is in it.
struct TransparentStart {
  float lo = 0.f, scale = 0.f;
  float below = -std::numeric_limits<float>::infinity(); ///< a table position, (x - lo) * scale
  TransparentStart() = default;
  explicit TransparentStart(std::initializer_list<const TransferFunctionTable*> tables);
  TV_INLINE bool operator()(float value) const { return (value - lo) * scale < below; }
};

} // namespace tv
