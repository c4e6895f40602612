#pragma once
// The widget tests' synthetic study: a T1 cube with a T1+T2 block inside it (codes 1 and 3)
// in a faint context, 48^3 voxels of 1 mm.
#include "Comparison/TumorComparison.h"
#include "Fixtures/TestFixtures.h"

namespace tv::test {

inline void loadCube(TumorComparison& module) {
  const Geometry g = makeGeometry(48, 48, 48, {1, 1, 1});
  ImageF context = makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 10.f; });
  ImageU8 index(g, 0);
  for (std::size_t k = 14; k < 34; ++k)
    for (std::size_t j = 14; j < 34; ++j)
      for (std::size_t i = 14; i < 34; ++i) index.at(i, j, k) = (i >= 20 && i < 28 && j >= 20 && k >= 20 && k < 28) ? 3 : 1;
  module.load(std::move(context), std::move(index));
}

} // namespace tv::test
