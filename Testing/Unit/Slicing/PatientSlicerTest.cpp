// The patient-axis reslicer: the acquisition orientation (direction matrix) does not change
// what a view shows, the radiological convention puts each patient side where a clinician
// expects it, and an oblique series resliced onto patient axes keeps world positions.
#include "Fixtures/TestFixtures.h"

#include "Comparison/SliceImage.h"
#include "Slicing/BitmapFont.h"
#include "Slicing/PatientSlicer.h"
#include "Slicing/SliceAnnotation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

const SliceAxis kAxes[3] = {SliceAxis::Sagittal, SliceAxis::Coronal, SliceAxis::Axial};

/// An axially stored volume (identity direction, anisotropic spacing) with distinct values.
/// The spacings put no pixel centre (1 mm apart) exactly halfway between two voxel centres,
/// where nearest neighbour would have to break a tie.
ImageF axialVolume() {
  const Geometry g = test::makeGeometry(20, 24, 16, {1.0, 1.5, 2.5}, {-10, -20, -15});
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i * 7 + j * 13 + k * k * 3 + (i * j) % 5); });
}

/// The same voxels stored as a sagittal series: rows run posterior, columns inferior, slices
/// from the patient's left to right (axes permuted and two of them flipped).
ImageF asSagittal(const ImageF& a) {
  const Geometry& ga = a.geometry;
  const std::size_t nx = ga.size[0], ny = ga.size[1], nz = ga.size[2];
  Geometry g;
  g.size = {ny, nz, nx};
  g.spacing = {ga.spacing.y, ga.spacing.z, ga.spacing.x};
  g.direction = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0));
  g.origin = ga.indexToWorld(glm::dvec3(double(nx - 1), 0, double(nz - 1)));
  ImageF b(g);
  for (std::size_t c = 0; c < nx; ++c)
    for (std::size_t r = 0; r < nz; ++r)
      for (std::size_t s = 0; s < ny; ++s) b.at(s, r, c) = a.at(nx - 1 - c, s, nz - 1 - r);
  return b;
}

/// Pixel with the largest value.
glm::ivec2 brightest(const std::vector<float>& values, const PatientSliceGrid& grid) {
  std::size_t best = 0;
  for (std::size_t n = 1; n < values.size(); ++n)
    if (values[n] > values[best]) best = n;
  return {int(best % std::size_t(grid.width)), int(best / std::size_t(grid.width))};
}

} // namespace

TEST(PatientSlicer, A_volume_stored_axially_and_stored_sagittally_gives_the_same_axial_coronal_and_sagittal_images) {
  const ImageF axial = axialVolume();
  const ImageF sagittal = asSagittal(axial);
  // The same world point is the same value (a check of the test's own permutation).
  const glm::dvec3 probe = axial.geometry.indexToWorld({3, 5, 7});
  ASSERT_FLOAT_EQ(sampleAt(sagittal, probe, SliceInterpolation::Nearest), axial.at(3, 5, 7));
  const glm::dvec3 through(-2.3, -4.1, 3.7); // off the voxel planes: interpolation matters
  for (SliceAxis axis : kAxes)
    for (SliceInterpolation interpolation : {SliceInterpolation::Linear, SliceInterpolation::Nearest}) {
      const PatientSliceGrid ga = patientSliceGrid(axial.geometry, axis, through);
      const PatientSliceGrid gs = patientSliceGrid(sagittal.geometry, axis, through);
      ASSERT_EQ(ga.width, gs.width);
      ASSERT_EQ(ga.height, gs.height);
      EXPECT_LT(glm::length(ga.origin - gs.origin), 1e-9);
      EXPECT_DOUBLE_EQ(ga.pixelSpacing, 1.0); // the smallest voxel spacing
      EXPECT_DOUBLE_EQ(ga.sliceStep, gs.sliceStep);
      EXPECT_EQ(ga.sliceIndex(), gs.sliceIndex());
      const std::vector<float> va = resliceValues(axial, ga, interpolation), vs = resliceValues(sagittal, gs, interpolation);
      int inside = 0;
      for (std::size_t n = 0; n < va.size(); ++n) {
        ASSERT_EQ(std::isnan(va[n]), std::isnan(vs[n])) << n;
        if (std::isnan(va[n])) continue;
        ++inside;
        ASSERT_NEAR(va[n], vs[n], 1e-3 * (1 + std::abs(va[n]))) << int(axis) << " pixel " << n;
      }
      EXPECT_GT(inside, int(va.size()) / 2);
    }
  // The rendered views (window, colours) agree too.
  SliceRequest r;
  r.windowLo = 0;
  r.windowHi = 400;
  r.through = through;
  for (SliceAxis axis : kAxes) {
    r.axis = axis;
    r.background = &axial;
    const SliceResult a = renderSlice(r);
    r.background = &sagittal;
    const SliceResult s = renderSlice(r);
    ASSERT_EQ(a.image.rgb.size(), s.image.rgb.size());
    for (std::size_t n = 0; n < a.image.rgb.size(); ++n) ASSERT_LE(std::abs(int(a.image.rgb[n]) - int(s.image.rgb[n])), 1) << n;
  }
}

TEST(PatientSlicer, A_marker_at_the_patients_left_anterior_superior_lands_right_top_in_axial_and_coronal) {
  // LPS: left +x, anterior -y, superior +z. Two storages: identity, and the x/y flip that
  // NIfTI's RAS becomes in LPS (the sample study's T1).
  const glm::dvec3 marker(6, -6, 6);
  for (const glm::dmat3& direction : {glm::dmat3(1.0), glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1))}) {
    Geometry g = test::makeGeometry(21, 21, 21, {1, 1, 1}, {0, 0, 0}, direction);
    g.origin = -(direction * glm::dvec3(10.0)); // the centre voxel at the world origin
    const ImageF volume = test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) {
      const double d = glm::length(g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - marker);
      return d < 1.5 ? float(100 - 10 * d) : 0.f; // one brightest voxel, a bright block around it
    });
    struct Expect {
      SliceAxis axis;
      bool right, top;
      const char* letters; // left right top bottom
    };
    for (const Expect& e : {Expect{SliceAxis::Axial, true, true, "RLAP"}, Expect{SliceAxis::Coronal, true, true, "RLSI"},
                            Expect{SliceAxis::Sagittal, false, true, "APSI"}}) {
      const PatientSliceGrid grid = patientSliceGrid(g, e.axis, marker);
      const glm::ivec2 at = brightest(resliceValues(volume, grid), grid);
      EXPECT_EQ(at.x > grid.width / 2, e.right) << int(e.axis);
      EXPECT_EQ(at.y < grid.height / 2, e.top) << int(e.axis);
      EXPECT_LT(glm::length(grid.pixelToWorld(at.x, at.y) - marker), 1e-6); // on the voxel grid here: exactly
      const SliceAnnotation a = annotateSlice(grid);
      EXPECT_EQ(std::string({a.left, a.right, a.top, a.bottom}), e.letters) << int(e.axis);
    }
  }
}

TEST(PatientSlicer, An_oblique_series_resliced_onto_patient_axes_keeps_a_markers_world_position_within_half_a_voxel) {
  const glm::dvec3 centre(1.3, -2.7, 4.1), spacing(1.0, 1.2, 1.5);
  const glm::dmat3 direction = test::rotation(30, glm::normalize(glm::dvec3(1, 2, 3)));
  Geometry g = test::makeGeometry(40, 36, 30, spacing, {0, 0, 0}, direction);
  g.origin = centre - direction * (spacing * glm::dvec3(19.3, 17.6, 14.2)); // the marker off the voxel centres
  const double sigma = 3;
  const ImageF volume = test::makeVolume(g, [&](std::size_t i, std::size_t j, std::size_t k) {
    const glm::dvec3 d = g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - centre;
    return float(std::exp(-glm::dot(d, d) / (2 * sigma * sigma)));
  });
  ImageU8 labels(g, 0);
  const glm::ivec3 block = slicesThrough(g, centre);
  for (int k = -2; k <= 2; ++k)
    for (int j = -2; j <= 2; ++j)
      for (int i = -2; i <= 2; ++i) labels.at(std::size_t(block.x + i), std::size_t(block.y + j), std::size_t(block.z + k)) = 1;
  const glm::dvec3 blockCentre = g.indexToWorld(glm::dvec3(block));
  for (SliceAxis axis : kAxes) {
    const PatientSliceGrid grid = patientSliceGrid(g, axis, centre);
    EXPECT_DOUBLE_EQ(grid.position, centre[int(axis)]);
    const std::vector<float> values = resliceValues(volume, grid);
    glm::dvec2 sum(0.0);
    double weight = 0;
    for (int v = 0; v < grid.height; ++v)
      for (int u = 0; u < grid.width; ++u) {
        const float x = values[std::size_t(v) * std::size_t(grid.width) + std::size_t(u)];
        if (std::isnan(x)) continue;
        sum += double(x) * glm::dvec2(u, v);
        weight += x;
      }
    ASSERT_GT(weight, 1);
    const glm::dvec3 found = grid.pixelToWorld(sum.x / weight, sum.y / weight);
    EXPECT_LT(glm::length(found - centre), 0.5 * spacing.x) << int(axis);
    // Round trip of the pixel <-> world mapping on the plane.
    const glm::dvec2 back = grid.worldToPixel(found);
    EXPECT_NEAR(back.x, sum.x / weight, 1e-9);
    EXPECT_NEAR(back.y, sum.y / weight, 1e-9);
    // Labels (nearest): the block's pixels centre on the block, through its centre plane.
    const PatientSliceGrid through = patientSliceGrid(g, axis, blockCentre);
    const std::vector<std::uint8_t> cut = resliceLabels(labels, through);
    glm::dvec2 at(0.0);
    int count = 0;
    for (int v = 0; v < through.height; ++v)
      for (int u = 0; u < through.width; ++u)
        if (cut[std::size_t(v) * std::size_t(through.width) + std::size_t(u)]) at += glm::dvec2(u, v), ++count;
    ASSERT_GT(count, 9);
    EXPECT_LT(glm::length(through.pixelToWorld(at.x / count, at.y / count) - blockCentre), 0.5 * spacing.z) << int(axis);
    EXPECT_EQ(labelAt(labels, blockCentre), 1);
  }
}

TEST(PatientSlicer, The_plane_covers_the_volume_with_square_pixels_and_its_corners_are_the_outer_pixel_edges) {
  const Geometry g = test::makeGeometry(10, 20, 5, {0.5, 1, 2}, {100, 200, 300});
  const PatientSliceGrid coronal = patientSliceGrid(g, SliceAxis::Coronal, {0, 210, 0});
  EXPECT_EQ(coronal.width, 10);  // 4.5 mm of x at 0.5 mm
  EXPECT_EQ(coronal.height, 17); // 8 mm of z at 0.5 mm
  EXPECT_EQ(coronal.sliceCount, 20);
  EXPECT_EQ(coronal.sliceIndex(), 10);
  const auto corners = coronal.corners();
  EXPECT_LT(glm::length(corners[0] - glm::dvec3(99.75, 210, 308.25)), 1e-9); // patient right, superior
  EXPECT_LT(glm::length(corners[2] - glm::dvec3(104.75, 210, 299.75)), 1e-9);
  const PatientSliceGrid big = patientSliceGrid(g, SliceAxis::Coronal, {0, 210, 0}, 0, 512);
  EXPECT_EQ(std::max(big.width, big.height), 512);
  EXPECT_NEAR(big.pixelSpacing, 8.0 / 511, 1e-12);
}

TEST(PatientSlicer, Annotations_burn_the_edge_letters_and_a_scale_bar_of_the_stated_length_into_the_image) {
  const Geometry g = test::makeGeometry(100, 100, 10, {1, 1, 1});
  const ImageF volume(g, 0.f);
  SliceRequest r;
  r.background = &volume;
  r.through = {50, 50, 4};
  r.annotate = true;
  const SliceResult s = renderSlice(r);
  EXPECT_EQ(s.annotation.position, "S 4.0 MM");
  EXPECT_EQ(s.annotation.slice, "5/10");
  EXPECT_DOUBLE_EQ(s.annotation.scaleBarMm, 20); // the longest 1-2-5 length within a quarter of 99 mm
  // The black image now has white pixels: the bar's row is white over its stated length.
  const int y = s.image.height - 2 - 2 + 0, x0 = 2;
  for (int x = x0; x < x0 + 20; ++x) EXPECT_EQ(s.image.rgb[(std::size_t(y) * 100 + std::size_t(x)) * 3], 255) << x;
  EXPECT_EQ(s.image.rgb[(std::size_t(y) * 100 + std::size_t(x0 + 22)) * 3], 0);
  // The top letter 'A' at the top centre: some white in its cell.
  int white = 0;
  for (int yy = 2; yy < 2 + kGlyphHeight; ++yy)
    for (int xx = 47; xx < 47 + kGlyphWidth; ++xx) white += s.image.rgb[(std::size_t(yy) * 100 + std::size_t(xx)) * 3] == 255;
  EXPECT_GT(white, 8);
}
