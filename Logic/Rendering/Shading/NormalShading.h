#pragma once
/// Blinn-Phong shading per voxel, interpolated: each voxel stores its unit normal (the
/// negated scalar gradient, thesis 2.2 "direction of largest change of scalar values")
/// encoded in 16 bits; each frame shades every encodable direction once into a table; a
/// sample takes the trilinear blend of its 8 corners' table entries (as VTK's fixed-point
/// mapper does). Shading the corners and blending keeps the shade between the corners'
/// shades, where normalising a blended gradient swings fast wherever the corner gradients
/// nearly cancel: on the sample T1 this halves the error a 0.5 mm step makes against a
/// 0.05 mm one (benchmark in Testing/Benchmarks/VtkPeerBenchmark.cpp).
///
/// Written by hand: VTK's direction encoders and shading tables live inside its mappers
/// (vtkEncodedGradientShader needs a vtkRenderer and a vtkVolume), and ITK has none.
#include "Core/Image.h"
#include "Core/Inline.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeSampler.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace tv {

/// Octahedral encoding of unit vectors: the sphere folded onto [-1, 1]^2, sampled on a
/// kNormalLevels^2 grid (worst angle error 0.63 degrees, see NormalShadingTest), plus one
/// code for "no normal" (zero gradient).
constexpr int kNormalLevels = 255;
constexpr std::uint16_t kNoNormal = std::uint16_t(kNormalLevels * kNormalLevels);
constexpr std::size_t kNormalCodes = std::size_t(kNoNormal) + 1;

/// `n` need not be unit; a zero or non-finite vector gives kNoNormal.
std::uint16_t encodeNormal(const glm::vec3& n);
/// The unit vector a code stands for; kNoNormal decodes to zero.
glm::vec3 decodeNormal(std::uint16_t code);

/// Per voxel, the code of the world-space unit normal -grad(scalar) (central differences,
/// clamped at the borders). Depends on the volume only, never on the transfer function.
struct NormalVolume {
  std::array<std::size_t, 3> size{};
  std::vector<std::uint16_t> codes;
  template <typename T>
  static NormalVolume build(const Image<T>& volume);
};

/// The normal code of voxel (i, j, k) computed directly: what NormalVolume stores there,
/// for renderers that may not keep the volume (memory).
template <typename T>
std::uint16_t voxelNormalCode(const VolumeSampler<T>& s, const glm::mat3& indexGradientToWorld, int i, int j, int k);
/// The same for voxel number `voxel` (x fastest).
template <typename T>
std::uint16_t voxelNormalCode(const VolumeSampler<T>& s, const glm::mat3& indexGradientToWorld, std::size_t voxel) {
  return voxelNormalCode(s, indexGradientToWorld, int(voxel % s.strideY), int((voxel / s.strideY) % std::size_t(s.ny)), int(voxel / s.strideZ));
}

/// The shading of every code for one frame: with a = albedo,
///   shade = a ambient + (a diffuse + specular) lightReaching,
/// diffuse = sum over lights of kd max(0, n.l) colour, specular = sum of ks max(0, n.h)^s
/// colour (none when n.l <= 0), n turned toward the viewer (two-sided). One view direction
/// for the frame (the camera's; OpenGL's and VTK's "infinite viewer"), so the table does
/// not depend on the pixel.
struct ShadingTable {
  /// Four floats per row so a corner's blend is one 4-wide multiply-add per row (GCC vector
  /// extensions: SSE2 here, any width a GPU port maps them to).
  typedef float Row __attribute__((vector_size(16)));
  struct Entry {
    Row diffuse{0.f, 0.f, 0.f, 0.f};  ///< rgb; w: 1 when the code has a normal, else 0
    Row specular{0.f, 0.f, 0.f, 0.f}; ///< rgb; w: 0
  };
  /// When every light is grey (the usual white lights), one row per code holds
  /// (diffuse, specular, weight, 0): half the table and half the blend.
  bool grey = false;
  std::vector<Row> greyRows;  ///< kNormalCodes, when grey
  std::vector<Entry> entries; ///< kNormalCodes, otherwise
  float ambient = 0.f;
  static ShadingTable build(const std::vector<ShadingLight>& lights, const glm::vec3& toEye, const BlinnPhongSettings& s);

  /// The blend of the entries of a cell's 8 corner codes, shaded for `albedo`, over the
  /// corners that have a normal (ambient only when none has).
  /// `corner(offset)` gives the code of the voxel at cell.base + offset.
  template <typename CodeAt>
  TV_INLINE glm::vec3 shade(const glm::vec3& albedo, const GridCell& c, CodeAt&& corner, const glm::vec3& lightReaching) const {
    const float gx = 1.f - c.fx, gy = 1.f - c.fy, gz = 1.f - c.fz;
    const float wxy[4] = {gx * gy, c.fx * gy, gx * c.fy, c.fx * c.fy};
    const std::size_t offsets[4] = {0, c.dx, c.dy, c.dy + c.dx};
    // Corners without a normal (homogeneous voxels) do not count (a lane sums the weight of
    // those that do), so the shade near an edge of a homogeneous region stays that of the
    // surface instead of fading toward ambient.
    if (grey) {
      Row sum{0.f, 0.f, 0.f, 0.f};
      const Row* table = greyRows.data();
      for (int n = 0; n < 4; ++n) sum += (wxy[n] * gz) * table[corner(offsets[n])] + (wxy[n] * c.fz) * table[corner(offsets[n] + c.dz)];
      const float scale = sum[2] > 0.f ? 1.f / sum[2] : 0.f;
      return albedo * ambient + (albedo * sum[0] + glm::vec3(sum[1])) * (lightReaching * scale);
    }
    Row diffuse{0.f, 0.f, 0.f, 0.f}, specular{0.f, 0.f, 0.f, 0.f};
    const Entry* table = entries.data();
    for (int n = 0; n < 4; ++n) {
      const Entry& lower = table[corner(offsets[n])];
      const Entry& upper = table[corner(offsets[n] + c.dz)];
      const float wl = wxy[n] * gz, wu = wxy[n] * c.fz;
      diffuse += wl * lower.diffuse + wu * upper.diffuse;
      specular += wl * lower.specular + wu * upper.specular;
    }
    const float scale = diffuse[3] > 0.f ? 1.f / diffuse[3] : 0.f;
    const glm::vec3 d(diffuse[0], diffuse[1], diffuse[2]), sp(specular[0], specular[1], specular[2]);
    return albedo * ambient + (albedo * d + sp) * (lightReaching * scale);
  }
};

} // namespace tv
