#pragma once
/// Curve skeleton of a binary mask by topology-preserving 3-D thinning: border voxels are
/// removed direction by direction (the six face directions in turn) when they are simple
/// points, not curve end points, and not the last layer in that direction (their opposite
/// neighbour is set), one at a time, so the topology (components, tunnels, cavities) never
/// changes. Chosen over Cornea's potential-field skeleton because it is
/// guaranteed to lie inside the object, keep one component per component and keep loops,
/// and never vanishes on thin or even-width shapes; ITK 5.2 in Debian has no thinning
/// filter (BinaryThinningImageFilter3D is a remote module), so it is written here.
#include "Core/Image.h"

#include <array>
#include <vector>

namespace tv {

/// Simple point test in the 3x3x3 neighbourhood (bit n = voxel (n % 3, n / 3 % 3, n / 9)
/// set, centre = bit 13): the object is 26-connected, the background 6-connected; p is
/// simple when its removal changes neither (topological numbers T26 = T6 = 1).
bool isSimplePoint(std::uint32_t neighbourhood);

/// The skeleton as a mask of the same grid (1 = skeleton).
ImageU8 curveSkeleton(const ImageU8& mask);

} // namespace tv
