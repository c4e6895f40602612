// Screen-space passes on hand-made depth buffers with known geometry.
#include "Rendering/RenderResult.h"
#include "Rendering/ScreenSpace/ScreenSpacePasses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace tv;

namespace {

RenderResult image(int w, int h, const std::function<float(int, int)>& depth) {
  RenderResult r;
  r.width = w;
  r.height = h;
  r.color.assign(std::size_t(w * h), glm::vec4(0.5f, 0.5f, 0.5f, 1.f));
  r.depth.resize(std::size_t(w * h));
  r.firstHit.assign(std::size_t(w * h), glm::vec3(0.f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) r.depth[r.index(x, y)] = depth(x, y);
  return r;
}

ScreenSpaceSettings defaults() { return ScreenSpaceSettings{}; }

} // namespace

TEST(Ssao, A_flat_plane_facing_the_camera_stays_unoccluded) {
  // Plus a little depth range elsewhere so the relative scale is defined.
  const RenderResult plane = image(64, 64, [](int x, int) { return x < 60 ? 100.f : 120.f; });
  const auto ao = screenSpaceAmbientOcclusion(plane, defaults());
  for (int y = 14; y < 50; ++y)
    for (int x = 14; x < 44; ++x) EXPECT_NEAR(ao[plane.index(x, y)], 1.0f, 0.01f) << x << "," << y;
}

TEST(Ssao, A_tilted_plane_stays_unoccluded_and_an_inner_corner_darkens) {
  const RenderResult tilted = image(64, 64, [](int x, int y) { return 100.f + 0.7f * x + 0.2f * y; });
  const auto flat = screenSpaceAmbientOcclusion(tilted, defaults());
  EXPECT_NEAR(flat[tilted.index(32, 32)], 1.0f, 0.01f);
  // A valley along x = 32: the centre is deeper than both sides (concave, seen from the eye).
  const RenderResult corner = image(64, 64, [](int x, int) { return 100.f - std::abs(x - 32) * 1.0f; });
  const auto ao = screenSpaceAmbientOcclusion(corner, defaults());
  EXPECT_LT(ao[corner.index(32, 32)], 0.9f);
  EXPECT_GT(ao[corner.index(32, 32) + 20], ao[corner.index(32, 32)]); // away from the crease: lighter
  // The same ridge the other way round (convex) is not occluded.
  const RenderResult ridge = image(64, 64, [](int x, int) { return 100.f + std::abs(x - 32) * 1.0f; });
  EXPECT_NEAR(screenSpaceAmbientOcclusion(ridge, defaults())[ridge.index(32, 32)], 1.0f, 0.01f);
}

TEST(DepthDarkening, Strength_zero_is_the_identity) {
  RenderResult step = image(40, 40, [](int x, int) { return x < 20 ? 50.f : 100.f; });
  const auto before = step.color;
  ScreenSpaceSettings s;
  s.depthDarkeningStrength = 0.0;
  applyDepthDarkening(step, s);
  EXPECT_EQ(step.color, before);
}

TEST(DepthDarkening, A_depth_step_darkens_only_the_far_side) {
  RenderResult step = image(40, 40, [](int x, int) { return x < 20 ? 50.f : 100.f; });
  applyDepthDarkening(step, defaults());
  EXPECT_LT(step.color[step.index(21, 20)].r, 0.45f); // far side next to the step
  EXPECT_EQ(step.color[step.index(18, 20)].r, 0.5f);  // near side unchanged
  EXPECT_EQ(step.color[step.index(39, 20)].r, 0.5f);  // far from the step: no change
}

TEST(Contours, Silhouettes_are_black_at_the_object_border_and_absent_inside) {
  RenderResult disc = image(48, 48, [](int x, int y) {
    return std::hypot(x - 24.0, y - 24.0) < 15 ? 100.f : RenderResult::noDepth();
  });
  applyContours(disc, defaults());
  EXPECT_EQ(disc.color[disc.index(24 + 14, 24)], glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(disc.color[disc.index(24, 24)].r, 0.5f);
}
