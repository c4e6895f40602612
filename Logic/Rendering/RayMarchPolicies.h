#pragma once
/// The shared policies of the ray-march core (RayMarch.h): classification of a scalar volume
/// by a transfer function table (with cell occupancy bits), the unshaded shading, and
/// front-to-back compositing with the surface and early-termination thresholds as knobs.
#include "Core/Inline.h"
#include "Rendering/AuxiliaryVolumes.h"
#include "Rendering/Compositing.h"
#include "Rendering/RayBox.h"
#include "Rendering/RenderResult.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/Shading/NormalShading.h"
#include "Rendering/TransferFunction.h"
#include "Rendering/VolumeSampler.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace tv {

/// How a classification reads the scalar: trilinear always (the fast instantiations), or as
/// the frame's interpolation says.
enum class Filtering { Trilinear, AsRequested };

/// A scalar sample classified by the TF table. Whole steps read opacity already corrected for
/// the step (`stepTable`); only a shortened last segment pays for the exact correction.
/// Cells whose occupancy bit is clear (zero opacity for certain) are neither interpolated nor
/// looked up, and not counted.
template <typename T, Filtering F>
struct TfClassification {
  struct Sample {
    GridCell cell;
    glm::vec3 rgb;
    float alpha;
  };
  VolumeSampler<T> sampler; ///< by value: its numbers stay in registers
  TransferFunctionTable::View stepTable, table;
  const std::uint64_t* cellBits = nullptr; ///< null: every cell is sampled
  bool trilinear = true;
  std::uint64_t samples = 0; ///< samples interpolated (the frame report's count)

  TransparentStart transparent; ///< of both tables (default: none)

  TfClassification(const VolumeSampler<T>& s, const TransferFunctionTable& step, const TransferFunctionTable& exact,
                   const CellOccupancy* cells, Interpolation interpolation, const TransparentStart& start = {})
      : sampler(s), stepTable(step), table(exact), cellBits(cells ? cells->bits.data() : nullptr),
        trilinear(interpolation == Interpolation::Trilinear), transparent(start) {}

  TV_INLINE bool operator()(const glm::vec3& q, double, double length, bool wholeStep, Sample& s) {
    const auto index = sampler.cellIndexInside(q);
    if (cellBits && !CellOccupancy::visible(cellBits, index.base)) return false; // air: zero opacity for certain
    s.cell = sampler.cellAt(index, q);
    const float value = F == Filtering::Trilinear || trilinear ? sampler.trilinearAt(s.cell) : sampler.nearestAt(s.cell);
    ++samples;
    if (transparent(value)) return false; // zero opacity, known before the lookup's loads
    glm::vec4 classified;
    if (wholeStep) {
      classified = stepTable.lookup(value);
      s.alpha = classified.a;
    } else {
      classified = table.lookup(value);
      s.alpha = correctedOpacity(classified.a, float(length));
    }
    s.rgb = glm::vec3(classified);
    return s.alpha > 0.f;
  }
};

/// The classified colour as it is.
struct Unshaded {
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3&) const {
    return s.rgb;
  }
};

/// Blinn-Phong from the frame's table of shaded normal codes and the cached normal volume
/// (Shading/NormalShading.h): a sample blends its 8 corners' shades, one view direction per
/// frame. `Sample` must carry the cell of its scalar (TfClassification does).
struct NormalTableShading {
  const ShadingTable* shading;
  const std::uint16_t* codes; ///< NormalVolume::codes
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3&) const {
    const std::uint16_t* corner = codes + s.cell.base;
    return shading->shade(s.rgb, s.cell, [corner](std::size_t offset) { return corner[offset]; }, glm::vec3(1.f));
  }
};

/// Blinn-Phong per sample on the opacity gradient (cached gradient volume, or six classified
/// samples when none is), for one ray's view direction.
template <typename T>
struct GradientBlinnPhong {
  const VolumeSampler<T>& sampler;
  const TransferFunctionTable& table;
  const GradientVolume* gradients; ///< null: gradients on the fly
  glm::mat3 indexGradientToWorld;
  glm::vec3 toEye;
  const std::vector<ShadingLight>& lights;
  const BlinnPhongSettings& phong;
  template <typename Sample>
  TV_INLINE glm::vec3 operator()(const Sample& s, const glm::vec3& q) const {
    const glm::vec3 g = gradients ? gradients->trilinearAt(s.cell) : opacityGradient(sampler, table, q, Interpolation::Trilinear);
    return shadeBlinnPhong(s.rgb, indexGradientToWorld * g, toEye, lights, phong);
  }
};

/// Front to back (eq. 2.9): records the depth and world point of the sample at which the
/// accumulated opacity first reaches `surface`, and ends the ray at `termination`.
struct FrontToBack {
  const Ray* ray = nullptr; ///< world ray, for the first-hit point
  float surface = 0.5f, termination = 0.99f;
  glm::vec4 color{0.f};
  float depth = RenderResult::noDepth();
  glm::vec3 hit{0.f};

  FrontToBack(const Ray& r, float surfaceOpacity, float terminationOpacity)
      : ray(&r), surface(surfaceOpacity), termination(terminationOpacity) {}

  template <typename Sample>
  TV_INLINE bool operator()(const glm::vec3& rgb, const Sample& s, double t, double length) {
    const float before = color.a;
    compositeFrontToBack(color, rgb, s.alpha);
    // One branch, taken once per ray (with && two, mispredicted at the samples around the surface).
    if (int(before < surface) & int(color.a >= surface)) {
      depth = float(t + 0.5 * length);
      hit = glm::vec3(ray->origin + ray->direction * (t + 0.5 * length));
    }
    return color.a >= termination;
  }
};

} // namespace tv
