// The tumor context view's anatomy controls: restricted to the brain mask, no context pixel
// lies outside the mask's projection (dilated by the one voxel interpolation reaches); a clip
// box removes the context on its side; a mask on another grid is refused.
#include "Fixtures/TestFixtures.h"

#include "Comparison/TumorComparison.h"
#include "Core/Error.h"
#include "Core/MaskedVolume.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

const glm::dvec3 kBrainCentre(20, 20, 20);
constexpr double kBrainRadius = 8;

/// A uniform opaque context (a "head" filling the volume), a small tumor inside the brain
/// ball, and the brain ball as mask.
struct Scene {
  TumorComparison module;
  ImageU8 brain;
  Scene() {
    const Geometry g = test::makeGeometry(41, 41, 41);
    ImageF context = test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 200.f; });
    ImageU8 index(g, 0);
    for (std::size_t k = 19; k < 22; ++k)
      for (std::size_t j = 19; j < 22; ++j)
        for (std::size_t i = 19; i < 22; ++i) index.at(i, j, k) = 1;
    brain = ImageU8(g, 0);
    for (std::size_t k = 0; k < 41; ++k)
      for (std::size_t j = 0; j < 41; ++j)
        for (std::size_t i = 0; i < 41; ++i)
          brain.at(i, j, k) = glm::length(glm::dvec3(double(i), double(j), double(k)) - kBrainCentre) <= kBrainRadius ? 1 : 0;
    module.load(std::move(context), std::move(index));
    TransferFunction tf;
    tf.color = {{0, {1, 1, 1}}};
    tf.opacity = {{0, 0}, {100, 0}, {150, 1}};
    module.setContextTf(tf);
    module.setOrbit(20, 10);
  }
  /// The view's request as the GUI renders it: no lens ring over the image.
  RenderResult render() { return renderContextView(module.contextViewRequest(64, 64, 0.5), module.graph()); }
};

/// Pixels that received context or tumor.
int drawnPixels(const RenderResult& r) {
  int n = 0;
  for (const glm::vec4& c : r.color) n += c.a > 0.01f;
  return n;
}

} // namespace

TEST(ContextView, Restricted_to_the_brain_mask_no_context_pixel_lies_outside_the_masks_projection) {
  Scene scene;
  const RenderResult whole = scene.render();
  scene.module.setBrainMask(scene.brain);
  scene.module.setContextInBrain(true);
  const RenderResult brain = scene.render();
  const Camera camera = scene.module.contextCamera();
  const Camera::PixelRays rays = camera.pixelRays(64, 64);
  int outsideWhole = 0, outsideBrain = 0, insideBrain = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const Ray ray = rays(x, y);
      const glm::dvec3 d = kBrainCentre - ray.origin;
      const double distance = glm::length(d - ray.direction * glm::dot(d, ray.direction));
      // The ball's projection, dilated by one voxel (trilinear interpolation reaches it) and
      // a voxel for the mask's voxel steps.
      const bool inProjection = distance <= kBrainRadius + 2.0;
      const std::size_t n = std::size_t(y) * 64 + std::size_t(x);
      if (!inProjection) outsideWhole += whole.color[n].a > 0.01f, outsideBrain += brain.color[n].a > 0.01f;
      else insideBrain += brain.color[n].a > 0.5f;
    }
  EXPECT_GT(outsideWhole, 500); // without the mask the head fills the view (the test could fail)
  EXPECT_EQ(outsideBrain, 0);
  EXPECT_GT(insideBrain, 100);  // and the brain itself is drawn
  EXPECT_LT(drawnPixels(brain), drawnPixels(whole));
}

TEST(ContextView, A_half_clip_removes_the_context_on_that_side_and_the_tumor_stays) {
  Scene scene;
  scene.module.setOrbit(0, 0); // from the front, superior up
  scene.module.clipHalf(2, +1); // cut away the superior half (z > 20 mm)
  EXPECT_DOUBLE_EQ(scene.module.state().clip.boxHi.z, 0.5);
  const RenderResult clipped = scene.render();
  int hits = 0;
  for (std::size_t n = 0; n < clipped.color.size(); ++n)
    if (std::isfinite(clipped.depth[n])) {
      const glm::dvec3 hit(clipped.firstHit[n]);
      if (glm::all(glm::lessThanEqual(glm::abs(hit - glm::dvec3(20.0)), glm::dvec3(2.1)))) continue; // the tumor block
      ++hits;
      EXPECT_LE(hit.z, 20.0 + 0.5) << n; // nothing of the superior half is hit
    }
  EXPECT_GT(hits, 500);
  // The tumor block (z 19..21) still shows where it is: the centre pixel hits it.
  const std::size_t centre = 32 * 64 + 32;
  ASSERT_TRUE(std::isfinite(clipped.depth[centre]));
  EXPECT_NEAR(clipped.firstHit[centre].y, 18.5, 1.0); // the block's front face (y = 19 - 0.5)
}

TEST(ContextView, A_brain_mask_on_another_grid_or_an_empty_one_is_refused) {
  const ImageF volume = test::makeVolume(test::makeGeometry(8, 8, 8), [](std::size_t i, std::size_t j, std::size_t k) { return float(3 + i + 8 * (j + 8 * k)); });
  EXPECT_THROW(maskedVolume(volume, ImageU8(test::makeGeometry(8, 8, 9), 1), "mask.nii.gz"), InputError);
  EXPECT_THROW(maskedVolume(volume, ImageU8(test::makeGeometry(8, 8, 8, glm::dvec3(2.0)), 1), "mask.nii.gz"), InputError);
  EXPECT_THROW(maskedVolume(volume, ImageU8(volume.geometry, 0), "mask.nii.gz"), InputError);
  ImageU8 half(volume.geometry, 0);
  for (std::size_t n = 0; n < 256; ++n) half.voxels[n] = 1;
  const ImageF masked = maskedVolume(volume, half);
  EXPECT_EQ(masked.voxels[10], 13.f);  // inside: kept
  EXPECT_EQ(masked.voxels[300], 0.f);  // outside: 0, below the volume's minimum 3
}
