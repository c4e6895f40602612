#pragma once
/// The ground truth of the sample study, computed from the design and the written masks:
/// true transforms (also written as ITK files), the tumor index in reference space built
/// with the true transforms by nearest-neighbour lookup, its exclusive region sizes, the
/// component counts, the changes between time points and the PET SUV facts.
#include "Core/Image.h"
#include "SampleStudyDesign.h"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>

namespace tv::sample {

nlohmann::json computeSampleTruth(const SampleStudyDesign& design, const std::array<std::array<ImageU8, 3>, 2>& masks,
                                  const Geometry& referenceGrid, const std::filesystem::path& root);

} // namespace tv::sample
