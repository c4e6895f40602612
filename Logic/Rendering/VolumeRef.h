#pragma once
/// The volume a render reads: float, or 8/16-bit integer voxels (a tumor index, a DICOM
/// series kept in its stored type). Every pass visits the alternative it gets, so each
/// voxel type runs its own instantiation of the same kernels.
#include "Core/Image.h"

#include <cstdint>
#include <variant>

namespace tv {

/// Calls X(T) for every voxel type a VolumeRef can hold: the explicit instantiations of the
/// renderer's templates use it, so a new voxel type is one edit here and in VolumeRef.
#define TV_FOR_EACH_VOXEL_TYPE(X) X(float) X(std::uint8_t) X(std::uint16_t) X(std::int16_t)

using VolumeRef = std::variant<const ImageF*, const Image<std::uint8_t>*, const Image<std::uint16_t>*, const Image<std::int16_t>*>;

inline const Geometry* volumeGeometry(const VolumeRef& v) {
  return std::visit([](auto* image) -> const Geometry* { return image ? &image->geometry : nullptr; }, v);
}
inline bool volumeEmpty(const VolumeRef& v) {
  return std::visit([](auto* image) { return !image || image->voxels.empty(); }, v);
}
inline const void* volumeVoxels(const VolumeRef& v) {
  return std::visit([](auto* image) -> const void* { return image ? image->voxels.data() : nullptr; }, v);
}
inline std::size_t volumeVoxelCount(const VolumeRef& v) {
  return std::visit([](auto* image) -> std::size_t { return image ? image->voxels.size() : 0; }, v);
}

} // namespace tv
