// The ellipsoid diagram's CPU renderer (Logic, no display): ray-ellipsoid intersection and a
// sphere's silhouette and depth against analytic values, headlight Phong at the centre,
// depth-sorted transparency, SSAO darkening where two ellipsoids meet, grey outside the
// lens and the lens ring.
#include "Fixtures/TestFixtures.h"

#include "Comparison/EllipsoidDiagramRenderer.h"
#include "Comparison/TumorViewRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

constexpr double kPi = 3.14159265358979323846;

EllipsoidDiagramItem sphere(const glm::dvec3& centre, double radius, int mask, double opacity) {
  EllipsoidDiagramItem item;
  item.ellipsoid.center = centre;
  item.ellipsoid.radii = glm::dvec3(radius);
  item.mask = mask;
  item.opacity = opacity;
  return item;
}

/// Looking along +y from (0, -distance, 0), superior up, 30 degrees vertical field of view.
EllipsoidDiagramRequest request(double distance, int size) {
  EllipsoidDiagramRequest r;
  r.camera.eye = glm::dvec3(0, -distance, 0);
  r.camera.target = glm::dvec3(0.0);
  r.camera.up = glm::dvec3(0, 0, 1);
  r.camera.verticalFieldOfViewDeg = 30;
  r.width = r.height = size;
  r.ssao = false;
  r.lensRing = false;
  return r;
}

float luminance(const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

} // namespace

TEST(EllipsoidDiagram, Ray_ellipsoid_intersection_matches_the_analytic_entry_and_exit) {
  Ellipsoid e;
  e.center = glm::dvec3(1, 2, 3);
  e.radii = glm::dvec3(10, 5, 2);
  // Rotated 90 degrees about z: the 10 mm axis along y, the 5 mm axis along -x.
  e.axes = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  const auto along = intersectEllipsoid(e, Ray{glm::dvec3(1, -50, 3), glm::dvec3(0, 1, 0)});
  ASSERT_TRUE(along);
  EXPECT_NEAR(along->enter, 50 + 2 - 10, 1e-9);
  EXPECT_NEAR(along->exit, 50 + 2 + 10, 1e-9);
  const auto across = intersectEllipsoid(e, Ray{glm::dvec3(-30, 2, 3), glm::dvec3(1, 0, 0)});
  ASSERT_TRUE(across);
  EXPECT_NEAR(across->enter, 31 - 5, 1e-9);
  EXPECT_NEAR(across->exit, 31 + 5, 1e-9);
  EXPECT_FALSE(intersectEllipsoid(e, Ray{glm::dvec3(-30, 2, 5.5), glm::dvec3(1, 0, 0)})); // above the 2 mm axis
  const glm::dvec3 n = ellipsoidNormal(e, glm::dvec3(1, 12, 3));
  EXPECT_NEAR(n.y, 1.0, 1e-12);
}

TEST(EllipsoidDiagram, A_spheres_silhouette_radius_and_centre_depth_match_the_analytic_values) {
  const double distance = 200, radius = 20;
  EllipsoidDiagramRequest r = request(distance, 101); // odd: the centre pixel's ray hits the centre
  r.ellipsoids = {sphere(glm::dvec3(0.0), radius, 1, 1.0)};
  const RenderResult image = renderEllipsoidDiagram(r);
  // The sphere subtends asin(R / D); in pixels tan(asin(R / D)) / tan(15 deg) * height / 2.
  const double expected = std::tan(std::asin(radius / distance)) / std::tan(15 * kPi / 180) * 0.5 * 101;
  int covered = 0;
  for (int x = 0; x < 101; ++x) covered += std::isfinite(image.depth[image.index(x, 50)]);
  EXPECT_NEAR(0.5 * covered, expected, 1.0); // pixel-centre sampling: within a pixel per side
  const std::size_t centre = image.index(50, 50);
  EXPECT_NEAR(image.depth[centre], distance - radius, 1e-3);
  // Headlight Phong, head-on (n.v = 1): red * (0.25 + 0.75) + specular 0.3 on every channel.
  EXPECT_NEAR(image.color[centre].r, 1.3f, 1e-4f);
  EXPECT_NEAR(image.color[centre].g, 0.3f, 1e-4f);
  EXPECT_NEAR(image.color[centre].a, 1.0f, 1e-6f);
  EXPECT_EQ(image.color[image.index(0, 0)], glm::vec4(0.f)); // the background
}

TEST(EllipsoidDiagram, Transparent_surfaces_composite_in_depth_order_whatever_the_list_order) {
  EllipsoidDiagramRequest r = request(200, 41);
  // A blue sphere of opacity 0.5 in front of an opaque red one; both head-on at the centre.
  r.ellipsoids = {sphere(glm::dvec3(0, 40, 0), 10, 1, 1.0), sphere(glm::dvec3(0, -20, 0), 5, 4, 0.5)};
  const glm::vec4 c = renderEllipsoidDiagram(r).color[std::size_t(20 * 41 + 20)];
  // 0.5 (0.3, 0.3, 1.3) + 0.5 (1.3, 0.3, 0.3) = (0.8, 0.3, 0.8).
  EXPECT_NEAR(c.r, 0.8f, 1e-4f);
  EXPECT_NEAR(c.g, 0.3f, 1e-4f);
  EXPECT_NEAR(c.b, 0.8f, 1e-4f);
  std::swap(r.ellipsoids[0], r.ellipsoids[1]);
  EXPECT_EQ(renderEllipsoidDiagram(r).color[std::size_t(20 * 41 + 20)], c);
}

TEST(EllipsoidDiagram, SSAO_visibly_darkens_where_two_half_transparent_ellipsoids_meet) {
  EllipsoidDiagramRequest r = request(150, 161);
  // Two spheres of 20 mm at x = -15 and +15: they cut each other in the circle x = 0,
  // radius 13.2 mm, a crease of the nearest surface the SSAO should shade. Opacity 0.5 (the
  // VTK path's SSAO changed no pixel there).
  r.ellipsoids = {sphere(glm::dvec3(-15, 0, 0), 20, 1, 0.5), sphere(glm::dvec3(15, 0, 0), 20, 2, 0.5)};
  const RenderResult plain = renderEllipsoidDiagram(r);
  r.ssao = true;
  const RenderResult shaded = renderEllipsoidDiagram(r);
  // The crease is the image's centre column; compare a band of 3 columns, |z| < 8 mm.
  double before = 0, after = 0, farBefore = 0, farAfter = 0;
  for (int y = 80 - 20; y <= 80 + 20; ++y) {
    for (int x = 79; x <= 81; ++x) {
      before += luminance(plain.color[plain.index(x, y)]);
      after += luminance(shaded.color[shaded.index(x, y)]);
    }
    // Control: the middle of the right sphere's face (x = +15 mm), convex, no crease.
    const int x = 80 + int(std::lround(15.0 / (150 * std::tan(15 * kPi / 180)) * 80.5));
    farBefore += luminance(plain.color[plain.index(x, y)]);
    farAfter += luminance(shaded.color[shaded.index(x, y)]);
  }
  // At least 15 % darker: well beyond the ~2 % a viewer can tell apart (Weber fraction of
  // luminance), so "visibly"; a convex face stays within 2 % (no crease, no shadow).
  ::testing::Test::RecordProperty("crease_luminance_ratio", std::to_string(after / before));
  ::testing::Test::RecordProperty("convex_face_luminance_ratio", std::to_string(farAfter / farBefore));
  EXPECT_LT(after, 0.85 * before) << "crease luminance " << after << " vs " << before << " without SSAO";
  EXPECT_GT(farAfter, 0.98 * farBefore);
}

TEST(EllipsoidDiagram, Outside_the_lens_surfaces_are_grey_and_the_lens_ring_is_drawn_red) {
  EllipsoidDiagramRequest r = request(200, 101);
  r.ellipsoids = {sphere(glm::dvec3(0.0), 20, 1, 1.0)};
  r.lensCentre = glm::dvec3(0, 0, 30); // above the sphere: its top inside, its centre outside
  r.lensRadiusMm = 18;
  r.lensRing = true;
  const RenderResult image = renderEllipsoidDiagram(r);
  // The lens sphere's silhouette, worked out here: centre (0, 0, 30) at depth 200 projects
  // 30 / 200 / tan(15 deg) * 50.5 pixels above the centre, radius as for the sphere above.
  const double tanHalf = std::tan(15 * kPi / 180), d = std::hypot(200.0, 30.0);
  const double cy = 50 - 30 / 200.0 / tanHalf * 50.5, radius = std::tan(std::asin(18 / d)) / tanHalf * 50.5;
  int red = 0, samples = 0;
  for (int a = 0; a < 32; ++a) {
    const double angle = 2 * kPi * a / 32;
    const int x = int(std::lround(50 + radius * std::cos(angle))), y = int(std::lround(cy + radius * std::sin(angle)));
    if (x < 0 || y < 0 || x >= 101 || y >= 101) continue;
    ++samples;
    red += image.color[image.index(x, y)] == glm::vec4(1, 0, 0, 1);
  }
  EXPECT_EQ(samples, 32);
  EXPECT_GE(red, samples - 2); // the ring is 3 px wide: rounding misses at most a couple
  // Off the ring, a surface point within 18 mm of the lens centre is in the mask's colour
  // (red: green and blue only the specular 0.3 at most), any other grey.
  int inside = 0, outside = 0;
  for (int y = 0; y < 101; ++y)
    for (int x = 0; x < 101; ++x) {
      const std::size_t n = image.index(x, y);
      if (!std::isfinite(image.depth[n]) || std::abs(std::hypot(x - 50.0, y - cy) - radius) <= 2.5) continue;
      const glm::vec4 c = image.color[n];
      if (glm::length(glm::dvec3(image.firstHit[n]) - r.lensCentre) < 18) {
        ++inside;
        EXPECT_GT(c.r, c.g + 0.2f) << x << "," << y;
      } else {
        ++outside;
        EXPECT_NEAR(c.r, c.g, 1e-4f) << x << "," << y;
        EXPECT_NEAR(c.g, c.b, 1e-4f) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 500);
}

TEST(EllipsoidDiagram, A_cancelled_render_throws_Cancelled_and_returns_no_image) {
  EllipsoidDiagramRequest r = request(200, 64);
  r.ellipsoids = {sphere(glm::dvec3(0.0), 20, 1, 1.0)};
  test::CancelAfter cancel(0);
  EXPECT_THROW(renderEllipsoidDiagram(r, cancel), Cancelled);
}
