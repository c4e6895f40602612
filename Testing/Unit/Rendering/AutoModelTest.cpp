// The "auto" model follows the guidelines of thesis 6.5 (and chapter 7 for masks), and says
// which model it chose and why.
#include "Fixtures/TestFixtures.h"

#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

using namespace tv;

namespace {

RenderRequest request(const ImageF& v, double softOpacity) {
  RenderRequest r;
  r.volume = &v;
  r.model = IlluminationModel::Auto;
  r.transferFunction.color = {{0, glm::dvec3(1.0)}, {100, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{0, 0.0}, {10, 0.0}, {50, softOpacity}, {100, 1.0}};
  r.camera = Camera::orbit(glm::dvec3(15.5), 120, 20, 20);
  r.width = r.height = 16;
  return r;
}

/// A ball of value 100 in 0, with a shell of 50 (soft tissue) around it when `soft`.
ImageF ball(bool soft, bool noisy) {
  return test::makeVolume(test::makeGeometry(32, 32, 32, {1, 1, 1}), [=](std::size_t i, std::size_t j, std::size_t k) {
    const double d = std::hypot(double(i) - 15.5, double(j) - 15.5, double(k) - 15.5);
    const float noise = noisy ? float((i * 7 + j * 13 + k * 29) % 5) : 0.f;
    if (d < 6) return 100.f;
    if (soft && d < 14) return 50.f + noise;
    return 0.f;
  });
}

} // namespace

TEST(AutoModel, An_opaque_binary_mask_gets_Phong_with_screen_space_ambient_occlusion) {
  const ImageF v = ball(false, false);
  EffectGraph graph;
  const RenderResult r = renderVolume(request(v, 0.1), graph);
  EXPECT_EQ(r.model, "phong");
  EXPECT_TRUE(r.passMs.count("ssao"));
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("binary mask"), std::string::npos);
}

TEST(AutoModel, Absolute_depth_on_clearly_structured_data_gets_half_angle_slicing_with_the_light_off_the_view_axis) {
  const ImageF v = ball(true, false); // three values; the shell is opaque under this TF
  RenderRequest r = request(v, 0.9);
  r.task = ViewingTask::AbsoluteDepth;
  EffectGraph graph;
  const RenderResult result = renderVolume(r, graph);
  EXPECT_EQ(result.model, "half-angle");
  EXPECT_NE(result.notes.at(0).find("upper left"), std::string::npos); // the headlight was moved
}

TEST(AutoModel, Soft_data_or_relative_tasks_get_directional_occlusion) {
  const ImageF v = ball(true, true);
  RenderRequest r = request(v, 0.05); // the soft shell is faint: few visible voxels are opaque
  r.task = ViewingTask::AbsoluteDepth;
  EffectGraph graph;
  const RenderResult soft = renderVolume(r, graph);
  EXPECT_EQ(soft.model, "directional-occlusion");
  EXPECT_NE(soft.notes.at(0).find("soft or noisy"), std::string::npos);
  r = request(v, 0.9);
  r.task = ViewingTask::RelativeSize;
  EffectGraph other;
  EXPECT_EQ(renderVolume(r, other).model, "directional-occlusion");
}
