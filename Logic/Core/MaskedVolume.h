#pragma once
/// A volume restricted to a mask (e.g. the brain of a T1): voxels outside the mask take the
/// volume's minimum (0 when the volume lies above 0: what a TF treats as air), so every
/// renderer draws nothing there and, interpolated, the edge of the
/// mask becomes a smooth surface (the brain surface) instead of voxel steps. Within one voxel
/// outside the mask interpolation still blends toward the inside values.
#include "Core/Image.h"

namespace tv {

/// Throws InputError naming `maskSource` when the mask is not on the volume's grid (size,
/// spacing, origin, direction) or holds no voxel.
ImageF maskedVolume(const ImageF& volume, const ImageU8& mask, const std::string& maskSource = "brain mask");

} // namespace tv
