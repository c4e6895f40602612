#pragma once
/// The scattering pass of sh-materials (thesis 5.4.2, eq. 5.5): at each projected grid point
/// whose material has a subsurface medium, L'mi is the sum of Lmi over the neighbourhood
/// N(x) weighted by the single-dipole profile Rd(|xi - x|) of Jensen et al. (2001), per
/// colour channel; at a point whose material is a Henyey-Greenstein phase function, the
/// result is then redistributed by it (convolution on the sphere: band l times g^l).
///
/// Weights are normalised to sum to 1 per channel (eq. 5.5's 1 / (pi |N|) depends on the
/// grid's units and would change the overall brightness with the grid): scattering moves
/// light, a uniformly lit medium stays as lit. Red travels furthest in skin, so shadows there
/// soften and redden. A grey (shadows-only) input stays grey: its weights are the mean of
/// the channels'.
#include "Core/Progress.h"
#include "Rendering/Illumination/ShMaterials/CoefficientVolumes.h"
#include "Rendering/Illumination/ShMaterials/Material.h"

#include <vector>

namespace tv {

/// `materialIndex`: per grid point, the index into `materials` (empty: every point has
/// materials[0], the one-material case, no per-point lookup). `radiusMm`: the neighbourhood.
ShmCoefficients scatterCoefficients(const ShmCoefficients& lmi, const std::vector<ProjectedMaterial>& materials,
                                    const std::vector<std::uint8_t>& materialIndex, double radiusMm,
                                    ProgressReporter& progress = silentProgress());

/// Per grid point of `lmi`'s grid, the material whose range holds the volume's value there.
template <typename T>
std::vector<std::uint8_t> gridMaterials(const Image<T>& volume, const ShmCoefficients& lmi, const std::vector<ProjectedMaterial>& materials);

/// Whether the materials ask for a scattering pass at all (a medium, or a phase function with g != 0).
bool materialsScatter(const std::vector<ProjectedMaterial>& materials);

} // namespace tv
