// The slice renderer (half angle slicing, directional and multidirectional occlusion)
// against closed forms: a homogeneous box seen through tilted slices integrates the same
// opacity per mm as the ray through it, the occlusion buffer of a headlight attenuates as
// the analytic integral says, and every light angle stays finite and gap-free.
#include "Fixtures/CountingCancel.h"
#include "Fixtures/TestFixtures.h"

#include "Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.h"
#include "Rendering/Illumination/Slicing/LightBuffer.h"
#include "Rendering/Illumination/Slicing/OpticalDepthTable.h"
#include "Rendering/RayBox.h"
#include "Rendering/VolumeRenderer.h"

#include "Core/Error.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

using namespace tv;

namespace {

ImageF homogeneousBox() {
  return test::makeVolume(test::makeGeometry(40, 30, 50, {1, 1, 1}), [](std::size_t, std::size_t, std::size_t) { return 1.f; });
}

RenderRequest boxRequest(const ImageF& v, IlluminationModel model, double alphaPerMm) {
  RenderRequest r;
  r.volume = &v;
  r.transferFunction.color = {{0.0, glm::dvec3(1.0)}, {1.0, glm::dvec3(1.0)}};
  r.transferFunction.opacity = {{-1.0, alphaPerMm}, {2.0, alphaPerMm}};
  r.model = model;
  r.rayCast.earlyTerminationOpacity = 1.0;
  r.width = r.height = 24;
  return r;
}

/// Length of a pixel's ray inside the box [0, size - 1] (unit spacing, identity direction).
double pathInBox(const RenderRequest& r, const ImageF& v, int x, int y) {
  const Ray ray = r.camera.pixelRays(r.width, r.height)(x, y);
  const Geometry& g = v.geometry;
  const RaySpan span = intersectBox(ray.origin - g.origin, ray.direction, glm::dvec3(0.0),
                                    glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1));
  return span.empty() ? 0.0 : span.exit - span.enter;
}

} // namespace

TEST(Slicing, Tilted_slices_integrate_the_analytic_opacity_for_light_ahead_at_90_degrees_and_opposite) {
  const ImageF v = homogeneousBox();
  const double alpha = 0.05, mu = -std::log1p(-alpha);
  for (double lightAzimuth : {0.0, 45.0, 90.0, 135.0, 180.0}) {
    RenderRequest r = boxRequest(v, IlluminationModel::HalfAngle, alpha);
    r.camera = Camera::orbit(glm::dvec3(19.5, 14.5, 24.5), 150, 35, 20, 30);
    r.lights = {RenderLight{lightAzimuth, 10, glm::dvec3(1.0), 1.0}};
    r.halfAngle.slices = 400;
    EffectGraph graph;
    const RenderResult image = renderVolume(r, graph);
    int covered = 0;
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        const glm::vec4 c = image.color[image.index(x, y)];
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.a)) << lightAzimuth;
        const double path = pathInBox(r, v, x, y);
        if (path < 3.0) continue; // rays clipping an edge cross only a few slices
        ++covered;
        // The box's extent along the slice normal is at most its diagonal (72 mm): a slice
        // gap is <= 0.18 mm, a pixel's segment <= 0.18 / cos(60 deg). The samples cover
        // the path to within one segment at each end.
        const double expectedT = std::exp(-mu * path);
        const double bound = 2.0 * 0.36 * mu;
        EXPECT_NEAR(std::log(1.0 - double(c.a)), std::log(expectedT), bound) << lightAzimuth << " " << x << "," << y;
      }
    EXPECT_GT(covered, 100);
  }
}

TEST(Slicing, Directional_occlusion_of_a_homogeneous_box_matches_the_analytic_integral) {
  // Headlight occlusion buffer along the centre ray: colour = integral of mu e^(-mu t)
  // e^(-mu t) dt over the path = (1 - T^2) / 2 with T the transmittance of the whole path.
  const ImageF v = homogeneousBox();
  const double alpha = 0.04, mu = -std::log1p(-alpha);
  RenderRequest r = boxRequest(v, IlluminationModel::DirectionalOcclusion, alpha);
  Camera c;
  c.target = glm::dvec3(19.5, 14.5, 24.5);
  c.eye = c.target - glm::dvec3(0, 0, 400);
  c.up = glm::dvec3(0, 1, 0);
  c.verticalFieldOfViewDeg = 0.5;
  r.camera = c;
  r.width = r.height = 3;
  r.directionalOcclusion.slices = 2000;
  r.directionalOcclusion.samples = 1; // no cone: the light travels exactly along the ray
  EffectGraph graph;
  const RenderResult image = renderVolume(r, graph);
  const glm::vec4 centre = image.color[image.index(1, 1)];
  const double T = std::exp(-mu * 49.0);
  EXPECT_NEAR(centre.a, 1.0 - T, 2e-3);
  EXPECT_NEAR(centre.r, (1.0 - T * T) / 2.0, 5e-3);
  // Without occlusion (the plain emission-absorption integral) it would be 1 - T: the test
  // tells the two apart.
  EXPECT_GT(std::abs((1.0 - T) - (1.0 - T * T) / 2.0), 0.1);
}

TEST(Slicing, One_and_two_threads_give_bitwise_identical_images) {
  const ImageF v = test::makeVolume(test::makeGeometry(32, 32, 32, {1, 1, 1}), [](std::size_t i, std::size_t j, std::size_t k) {
    return float((i * 7 + j * 3 + k * 5) % 11) / 10.f;
  });
  for (IlluminationModel model : {IlluminationModel::HalfAngle, IlluminationModel::DirectionalOcclusion,
                                  IlluminationModel::MultidirectionalOcclusion}) {
    RenderRequest r = boxRequest(v, model, 0.3);
    r.transferFunction.opacity = {{0.0, 0.0}, {1.0, 0.6}};
    r.camera = Camera::orbit(glm::dvec3(15.5), 120, 20, 30);
    r.lights = {RenderLight{30, 20, glm::dvec3(1.0), 1.0}};
    r.width = r.height = 40;
    r.threads = 1;
    EffectGraph g1, g2;
    const RenderResult one = renderVolume(r, g1);
    r.threads = 2;
    const RenderResult two = renderVolume(r, g2);
    ASSERT_EQ(one.color.size(), two.color.size());
    EXPECT_EQ(0, std::memcmp(one.color.data(), two.color.data(), one.color.size() * sizeof(glm::vec4))) << one.model;
  }
}

TEST(Slicing, Multidirectional_occlusion_clamps_a_light_behind_the_volume_and_says_so) {
  const ImageF v = homogeneousBox();
  RenderRequest r = boxRequest(v, IlluminationModel::MultidirectionalOcclusion, 0.05);
  r.camera = Camera::orbit(glm::dvec3(19.5, 14.5, 24.5), 150, 0, 0);
  for (double azimuth : {60.0, 120.0, 180.0}) {
    r.lights = {RenderLight{azimuth, 0, glm::dvec3(1.0), 1.0}};
    std::string note;
    const SlicingPlan plan = multidirectionalOcclusionPlan(r, &note);
    const double angle = glm::degrees(std::acos(glm::dot(plan.toLight, -r.camera.forward())));
    EXPECT_LE(angle, kMaxLightAngleDeg + 1e-9) << azimuth;
    EXPECT_EQ(note.empty(), azimuth <= kMaxLightAngleDeg) << azimuth;
    EffectGraph graph;
    const RenderResult image = renderVolume(r, graph);
    EXPECT_EQ(image.notes.size(), azimuth <= kMaxLightAngleDeg ? 0u : 1u);
    for (const glm::vec4& c : image.color) ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.a));
  }
}

TEST(Slicing, The_pixel_setup_before_the_first_slice_polls_for_a_cancel_per_image_row) {
  // Found by Python's Ctrl-C test: at 1536^2 the setup before the first slice (each pixel's
  // slice range, then each row's pixels leaped past empty bricks and sorted) took 0.67 of a
  // 1.2 s frame and polled nobody. With a TF that makes everything transparent no slice is
  // drawn at all, so only the setup can see this cancel: it must stop the frame, within the
  // rows in flight.
  const ImageF v = homogeneousBox();
  const int workers = tbb::this_task_arena::max_concurrency();
  for (IlluminationModel model : {IlluminationModel::HalfAngle, IlluminationModel::DirectionalOcclusion,
                                  IlluminationModel::MultidirectionalOcclusion}) {
    RenderRequest r = boxRequest(v, model, 0.0);
    r.camera = Camera::orbit(glm::dvec3(19.5, 14.5, 24.5), 150, 35, 20);
    r.lights = {RenderLight{30, 20, glm::dvec3(1.0), 1.0}};
    r.width = r.height = 48;
    EffectGraph graph;
    renderVolume(r, graph); // the structures first: only the frame's own polls count below
    test::CountingCancel cancel(3);
    EXPECT_THROW(renderVolume(r, graph, cancel), Cancelled) << int(model);
    EXPECT_LE(cancel.asked(), 3 + 1 + workers) << int(model);
  }
}

TEST(Slicing, The_inline_segment_opacity_equals_one_minus_exp_to_float_precision) {
  // OpticalDepthTable::segmentOpacity replaces libm's expm1f per sample (a Taylor series below
  // 0.5, Cephes' expf above): against the double-precision 1 - exp(-d) over the whole range a
  // segment's optical depth takes, tiny (alpha ~ 1e-9: opacity must not vanish) to past the
  // point where no light passes.
  double worstRelative = 0, worstAbsolute = 0;
  for (double d = 1e-9; d < 120; d *= 1.0007) {
    const double want = -std::expm1(-d);
    const double got = OpticalDepthTable::segmentOpacity(float(d));
    const double wantOfFloat = -std::expm1(-double(float(d))); // the argument's own rounding is not the function's
    worstRelative = std::max(worstRelative, std::abs(got - wantOfFloat) / wantOfFloat);
    worstAbsolute = std::max(worstAbsolute, std::abs(got - want));
  }
  EXPECT_LT(worstRelative, 3e-7);
  EXPECT_LT(worstAbsolute, 2e-7);
  EXPECT_EQ(OpticalDepthTable::segmentOpacity(0.f), 0.f);
  EXPECT_EQ(OpticalDepthTable::segmentOpacity(1e4f), 1.f);
}

TEST(Slicing, The_cone_blur_of_a_row_is_each_texels_weighted_sum_of_its_taps) {
  // Second method: per texel, the taps' weight x light summed one texel at a time in kernel
  // order. The blur keeps 16 texels' sums in registers over all taps (AVX where the CPU has
  // it, no fused multiply-add): it must give the same bits, for segments of every length
  // around the 16-texel blocks and at the rows' pads (which read 1).
  const slicing::BlurKernel blur = slicing::BlurKernel::of({{0.0, 0.0}, {0.7, 0.1}, {-0.3, 0.8}, {-0.6, -0.5}, {0.2, -0.9}}, 2.3);
  ASSERT_GT(blur.taps.size(), 8u);
  ASSERT_GE(blur.reach, 2);
  slicing::LightBuffer from, to, naive;
  from.allocate(53, 9, blur.reach);
  to.allocate(53, 9, blur.reach);
  for (int b = 0; b < 9; ++b)
    for (int a = 0; a < 53; ++a) from.row(b)[a] = float((a * 7 + b * 13) % 17) / 16.f;
  for (const auto& [aLo, aHi] : std::vector<std::pair<int, int>>{{0, 52}, {3, 18}, {5, 20}, {0, 14}, {40, 52}, {7, 7}, {9, 8}}) {
    for (int b = 0; b < 9; ++b) {
      std::fill(to.data.begin(), to.data.end(), -1.f);
      blur.applyRow(from, to, b, aLo, aHi);
      for (int a = 0; a < 53; ++a) {
        if (a < aLo || a > aHi) {
          ASSERT_EQ(to.row(b)[a], -1.f) << "texel " << a << " outside the segment was written";
          continue;
        }
        float sum = 0.f;
        for (const slicing::BlurKernel::Tap& t : blur.taps) sum += t.weight * from.row(b + t.db)[a + t.da];
        ASSERT_EQ(to.row(b)[a], sum) << "row " << b << " texel " << a << " of [" << aLo << ", " << aHi << "]";
      }
#if defined(__x86_64__) && defined(__GNUC__)
      if (__builtin_cpu_supports("avx2")) {
        std::vector<float> baseline(to.row(b), to.row(b) + 53);
        std::fill(to.data.begin(), to.data.end(), -1.f);
        blur.applyRowAvx2(from, to, b, aLo, aHi);
        for (int a = 0; a < 53; ++a) ASSERT_EQ(to.row(b)[a], baseline[std::size_t(a)]) << "AVX copy, row " << b << " texel " << a;
      }
#endif
    }
  }
}
