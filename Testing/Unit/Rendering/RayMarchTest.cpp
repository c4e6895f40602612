// The ray-march core (Rendering/RayMarch.h) that the ray caster, the tumor context view and the
// closeup share: its samples tile the span exactly for any step, leaping over empty bricks
// takes exactly the samples the full march takes there, a homogeneous medium integrates to the
// analytic opacity 1 - (1 - alpha)^length, and early termination stops at the sample the
// threshold predicts, also in the context view, where the threshold is a request knob.
#include "Fixtures/TestFixtures.h"

#include "Comparison/TumorViewRenderer.h"
#include "Rendering/RayMarch.h"
#include "Rendering/RayMarchPolicies.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace tv;

namespace {

/// Records every sample the march takes.
struct Taken {
  glm::vec3 q;
  double t, length;
  bool whole;
};

MarchRay alongX(double enter, double exit, double step, double y = 5, double z = 5) {
  MarchRay m;
  m.origin = glm::dvec3(0.0, y, z);
  m.direction = glm::dvec3(1.0, 0.0, 0.0);
  m.inverse = reciprocal(m.direction);
  m.enter = enter;
  m.exit = exit;
  m.step = step;
  return m;
}

std::vector<Taken> samplesOf(const MarchRay& m, const BrickLookup& bricks) {
  std::vector<Taken> taken;
  marchSamples(m, bricks, [&](const glm::vec3& q, double t, double length, bool whole) {
    taken.push_back({q, t, length, whole});
    return false;
  });
  return taken;
}

/// A homogeneous medium of one opacity per mm and one colour.
TransferFunctionTable uniformTable(float alphaPerMm) {
  TransferFunction tf;
  tf.color = {{0, {1, 1, 1}}};
  tf.opacity = {{0, alphaPerMm}, {1, alphaPerMm}};
  return TransferFunctionTable::build(tf, 0, 1);
}

TransferFunctionTable corrected(TransferFunctionTable table, double step) {
  for (glm::vec4& e : table.entries) e.a = correctedOpacity(e.a, float(step));
  return table;
}

} // namespace

TEST(RayMarch, Samples_tile_the_span_exactly_at_their_middles_with_a_shortened_last_one) {
  for (double step : {0.5, 0.3, 0.7}) {
    const MarchRay m = alongX(1.25, 8.0, step);
    const std::vector<Taken> taken = samplesOf(m, noBricks());
    const std::size_t expected = std::size_t(std::ceil((m.exit - m.enter) / step - 1e-9));
    ASSERT_EQ(taken.size(), expected) << step;
    double covered = 0;
    for (std::size_t k = 0; k < taken.size(); ++k) {
      EXPECT_NEAR(taken[k].t, m.enter + double(k) * step, 1e-9);
      EXPECT_NEAR(taken[k].q.x, taken[k].t + 0.5 * taken[k].length, 1e-4); // at the segment's middle
      EXPECT_EQ(taken[k].whole, k + 1 < taken.size() || std::abs(taken[k].length - step) < 1e-12);
      covered += taken[k].length;
    }
    EXPECT_NEAR(covered, m.exit - m.enter, 1e-9) << step;
  }
}

TEST(RayMarch, Leaping_over_empty_bricks_takes_exactly_the_samples_of_the_full_march_in_visible_ones) {
  // Visible only for x in [20, 27] (bricks of 4: the bricks 5 and 6 along x), air elsewhere.
  const ImageF v = test::makeVolume(test::makeGeometry(40, 12, 12), [](std::size_t i, std::size_t, std::size_t) { return i >= 20 && i <= 27 ? 1.f : 0.f; });
  TransferFunction tf;
  tf.color = {{0, {1, 1, 1}}};
  tf.opacity = {{0, 0}, {0.5, 0}, {1, 1}};
  const TransferFunctionTable table = TransferFunctionTable::build(tf, 0, 1);
  const BrickMinMax minMax = BrickMinMax::build(v, 4);
  const std::vector<std::uint8_t> classes = classifyBricks(minMax, table);
  const BrickLookup bricks(&minMax, &classes);
  const MarchRay m = alongX(0.0, 39.0, 0.5);
  const std::vector<Taken> all = samplesOf(m, noBricks()), leaped = samplesOf(m, bricks);
  EXPECT_LT(leaped.size(), all.size() / 2); // most of the ray is leaped over
  std::size_t next = 0, inVisible = 0;
  for (const Taken& s : all) {
    if (bricks.empty(s.q)) continue;
    ++inVisible;
    ASSERT_LT(next, leaped.size());
    while (next < leaped.size() && leaped[next].t < s.t) ++next; // leaped samples are a subset, in order
    ASSERT_LT(next, leaped.size());
    EXPECT_EQ(leaped[next].q, s.q); // the same place, bit for bit
    EXPECT_EQ(leaped[next].t, s.t);
  }
  EXPECT_GT(inVisible, 10u);
}

TEST(RayMarch, A_homogeneous_medium_integrates_to_the_analytic_opacity_for_any_step) {
  const ImageF v = test::makeVolume(test::makeGeometry(20, 12, 12), [](std::size_t, std::size_t, std::size_t) { return 0.5f; });
  const VolumeSampler<float> sampler(v);
  const float alpha = 0.1f;
  const TransferFunctionTable exact = uniformTable(alpha);
  const Ray world{glm::dvec3(0.0), glm::dvec3(1, 0, 0)};
  for (double step : {0.5, 0.3, 0.7}) {
    const TransferFunctionTable stepTable = corrected(exact, step);
    TfClassification<float, Filtering::Trilinear> classify(sampler, stepTable, exact, nullptr, Interpolation::Trilinear);
    Unshaded shade;
    FrontToBack composite(world, 0.5f, 1.f); // never terminates
    const MarchRay m = alongX(0.6, 17.9, step);
    EXPECT_FALSE(marchRay(m, noBricks(), classify, shade, composite));
    const double analytic = 1.0 - std::pow(1.0 - alpha, m.exit - m.enter); // eq. 2.7 over the span
    EXPECT_NEAR(composite.color.a, analytic, 1e-5) << step;
    EXPECT_NEAR(composite.color.r, analytic, 1e-5) << step; // white medium: premultiplied colour = opacity
    // The surface is recorded at the sample where the accumulated opacity first reaches 0.5.
    const double steps = std::ceil(std::log(0.5) / (step * std::log(1.0 - alpha)) - 1e-9);
    EXPECT_NEAR(composite.depth, m.enter + (steps - 0.5) * step, 1e-4) << step;
  }
}

TEST(RayMarch, Early_termination_stops_at_the_first_sample_reaching_the_threshold) {
  const ImageF v = test::makeVolume(test::makeGeometry(40, 12, 12), [](std::size_t, std::size_t, std::size_t) { return 0.5f; });
  const VolumeSampler<float> sampler(v);
  const float alpha = 0.2f;
  const double step = 0.5;
  const TransferFunctionTable exact = uniformTable(alpha), stepTable = corrected(exact, step);
  const Ray world{glm::dvec3(0.0), glm::dvec3(1, 0, 0)};
  for (float threshold : {0.9f, 0.99f}) {
    TfClassification<float, Filtering::Trilinear> classify(sampler, stepTable, exact, nullptr, Interpolation::Trilinear);
    Unshaded shade;
    FrontToBack composite(world, 0.5f, threshold);
    EXPECT_TRUE(marchRay(alongX(0.0, 39.0, step), noBricks(), classify, shade, composite));
    // Transmittance after n samples: (1 - alpha)^(n step) <= 1 - threshold.
    const std::uint64_t expected = std::uint64_t(std::ceil(std::log(1.0 - threshold) / (step * std::log(1.0 - alpha)) - 1e-6));
    EXPECT_EQ(classify.samples, expected) << threshold;
    EXPECT_GE(composite.color.a, threshold);
  }
}

TEST(RayMarch, The_context_views_termination_threshold_is_a_knob) {
  // A uniform context of 0.05 per mm filling the volume, no tumor: the centre ray's opacity
  // stops just past the threshold, or integrates the whole depth when the knob says never.
  const Geometry g = test::makeGeometry(32, 32, 32);
  const ImageF context = test::makeVolume(g, [](std::size_t, std::size_t, std::size_t) { return 200.f; });
  const ImageU8 index(g, 0);
  ContextViewRequest r;
  r.context = &context;
  r.index = &index;
  r.contextTf.color = {{0, {1, 1, 1}}};
  r.contextTf.opacity = {{0, 0.05}, {255, 0.05}};
  r.camera = Camera::orbit(glm::dvec3(15.5), 120, 0, 0, 30.0);
  r.width = r.height = 16;
  const std::size_t centre = 8 * 16 + 8;
  const float stepAlpha = correctedOpacity(0.05f, float(r.stepMm));
  for (double threshold : {0.3, 0.6}) {
    r.earlyTerminationOpacity = threshold;
    EffectGraph graph;
    const RenderResult image = renderContextView(r, graph);
    EXPECT_GE(image.color[centre].a, threshold);
    EXPECT_LT(image.color[centre].a, threshold + stepAlpha) << threshold; // the sample after would add at most one step
  }
  r.earlyTerminationOpacity = 1;
  EffectGraph graph;
  EXPECT_NEAR(renderContextView(r, graph).color[centre].a, 1.0 - std::pow(0.95, 31.0), 2e-3); // the 31 mm of the voxel box
}
