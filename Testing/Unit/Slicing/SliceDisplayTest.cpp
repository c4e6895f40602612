// What the 2D views draw besides the resliced grey: PET fused over the T1 (hot colour map, its
// own window and opacity, on its own grid through a registration transform), masks as
// outlines, the surface-change mask's two time points (solid / dashed), window presets, the
// DICOM window as the default, and the module's other backgrounds and readout.
#include "Fixtures/TestFixtures.h"

#include "Comparison/SliceImage.h"
#include "Comparison/TumorComparison.h"
#include "Core/Error.h"
#include "IO/DicomSeriesWriter.h"
#include "Slicing/DisplayVolume.h"
#include "Slicing/WindowPresets.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {

/// 40 x 40 x 9 mm, 1 mm voxels at the origin: pixel (u, v) of the axial plane is world (u, v, z).
Geometry t1Grid() { return test::makeGeometry(40, 40, 9); }

glm::ivec3 pixel(const RgbImage& image, int u, int v) {
  const std::size_t n = (std::size_t(v) * std::size_t(image.width) + std::size_t(u)) * 3;
  return {image.rgb[n], image.rgb[n + 1], image.rgb[n + 2]};
}

SliceRequest axialRequest(const ImageF& background) {
  SliceRequest r;
  r.background = &background;
  r.axis = SliceAxis::Axial;
  r.through = glm::dvec3(0, 0, 4);
  r.windowLo = 0;
  r.windowHi = 120;
  return r;
}

} // namespace

TEST(SliceDisplay, A_fused_PET_pixel_is_the_analytic_blend_of_the_windowed_grey_and_the_hot_colour_of_the_PET_there) {
  const ImageF t1 = test::makeVolume(t1Grid(), [](std::size_t, std::size_t, std::size_t) { return 60.f; }); // grey 0.5
  // The PET on its own coarser grid, linear in its world x (so linear interpolation is exact),
  // and displaced: reference point p is PET point p + (5, 0, 0).
  const Geometry petGrid = test::makeGeometry(30, 30, 8, glm::dvec3(2.0), glm::dvec3(-10, -10, -4));
  const ImageF pet = test::makeVolume(petGrid, [&](std::size_t i, std::size_t, std::size_t) { return float(0.1 * (petGrid.indexToWorld(glm::dvec3(double(i), 0, 0)).x + 10)); });
  SliceRequest r = axialRequest(t1);
  r.fusion = &pet;
  r.fusionTransform.translation = glm::dvec3(5, 0, 0);
  r.fusionLo = 1.6;
  r.fusionHi = 7.6;
  r.fusionOpacity = 0.4;
  const SliceResult result = renderSlice(r);
  // Below the window's low end the PET is transparent: at x = 0 the PET is 1.5, the grey stays.
  EXPECT_EQ(pixel(result.image, 0, 17), glm::ivec3(128));
  for (int u : {2, 9, 20, 31}) {
    // PET at reference x = u: its world x is u + 5, its value 0.1 (u + 15) SUV.
    const double suv = 0.1 * (u + 5 + 10);
    const double t = (suv - 1.6) / 6;
    const glm::dvec3 hot(std::clamp(3 * t, 0.0, 1.0), std::clamp(3 * t - 1, 0.0, 1.0), std::clamp(3 * t - 2, 0.0, 1.0));
    const glm::dvec3 expected = 0.6 * glm::dvec3(0.5) + 0.4 * hot;
    const glm::ivec3 got = pixel(result.image, u, 17);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c] * 255, 1.0) << "u " << u << " channel " << c;
  }
}

TEST(SliceDisplay, Masks_as_outlines_colour_only_the_boundary_pixels_and_leave_the_inside_grey) {
  const ImageF t1 = test::makeVolume(t1Grid(), [](std::size_t, std::size_t, std::size_t) { return 60.f; });
  ImageU8 index(t1Grid(), 0);
  for (std::size_t k = 0; k < 9; ++k)
    for (std::size_t j = 10; j < 20; ++j)
      for (std::size_t i = 10; i < 20; ++i) index.at(i, j, k) = 2; // T2 at time point 1: green
  SliceRequest r = axialRequest(t1);
  r.index = &index;
  r.maskContours = true;
  const SliceResult outlined = renderSlice(r);
  EXPECT_EQ(pixel(outlined.image, 10, 15), glm::ivec3(0, 255, 0)); // left edge of the square
  EXPECT_EQ(pixel(outlined.image, 19, 12), glm::ivec3(0, 255, 0)); // right edge
  EXPECT_EQ(pixel(outlined.image, 15, 15), glm::ivec3(128, 128, 128)); // inside: the grey
  EXPECT_EQ(pixel(outlined.image, 9, 15), glm::ivec3(128, 128, 128));  // outside
  r.maskContours = false;
  r.maskOpacity = 0.5;
  const SliceResult filled = renderSlice(r);
  EXPECT_EQ(pixel(filled.image, 15, 15), glm::ivec3(64, 191, 64)); // 0.5 grey + 0.5 green
}

TEST(SliceDisplay, The_change_masks_first_time_point_is_a_solid_outline_and_its_second_a_dashed_one) {
  const ImageF t1 = test::makeVolume(t1Grid(), [](std::size_t, std::size_t, std::size_t) { return 0.f; });
  ImageU8 index(t1Grid(), 0);
  for (std::size_t k = 0; k < 9; ++k)
    for (std::size_t j = 5; j < 30; ++j)
      for (std::size_t i = 5; i < 15; ++i) index.at(i, j, k) |= 1; // T1 mask, time point 1
  for (std::size_t k = 0; k < 9; ++k)
    for (std::size_t j = 5; j < 30; ++j)
      for (std::size_t i = 20; i < 30; ++i) index.at(i, j, k) |= 8; // T1 mask, time point 2
  SliceRequest r = axialRequest(t1);
  r.index = &index;
  r.maskOpacity = 0; // only the outlines
  r.changeMask = 1;
  const SliceResult result = renderSlice(r);
  // Time point 1: every pixel of its left edge (u = 5, v = 6..28) is drawn.
  int solid = 0, dashed = 0, gaps = 0;
  for (int v = 6; v < 29; ++v) solid += pixel(result.image, 5, v) != glm::ivec3(0);
  for (int v = 6; v < 29; ++v) (pixel(result.image, 20, v) != glm::ivec3(0) ? dashed : gaps)++;
  EXPECT_EQ(solid, 23);
  EXPECT_GT(dashed, 6);
  EXPECT_GT(gaps, 6);
  EXPECT_EQ(pixel(result.image, 5, 12), glm::ivec3(255, 0, 0)); // the T1 mask's red
  EXPECT_EQ(pixel(result.image, 10, 12), glm::ivec3(0));         // inside: nothing
  r.changeMask = 0;
  EXPECT_EQ(pixel(renderSlice(r).image, 5, 12), glm::ivec3(0));  // off: no outline
}

TEST(SliceDisplay, Window_presets_take_percentiles_of_the_tissue_and_pet_suv_needs_SUV) {
  // Values 1..1000 once each, plus as many voxels of air (0): the tissue is what lies above
  // 5 % of the range (50), i.e. 51..1000.
  const Geometry g = test::makeGeometry(20, 10, 10);
  const ImageF volume = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    const std::size_t n = i + 20 * (j + 10 * k);
    return n % 2 ? 0.f : float(n / 2 + 1);
  });
  const ValueWindow brain = windowPreset("brain", volume, false);
  EXPECT_NEAR(brain.lo, 51 + 0.01 * 949, 1.0);
  EXPECT_NEAR(brain.hi, 51 + 0.98 * 949, 1.0);
  const ValueWindow t2 = windowPreset("t2", volume, false);
  EXPECT_NEAR(t2.hi, 51 + 0.995 * 949, 1.0);
  const ValueWindow suv = windowPreset("pet-suv", volume, true);
  EXPECT_EQ(suv.lo, 0);
  EXPECT_EQ(suv.hi, 6);
  EXPECT_THROW(windowPreset("pet-suv", volume, false), InputError);
  EXPECT_THROW(windowPreset("lung", volume, false), InputError);
}

TEST(SliceDisplay, The_DICOM_window_of_a_series_is_read_and_becomes_the_default_window) {
  test::TempFolder folder;
  const ImageF volume = test::makeVolume(test::makeGeometry(8, 8, 4), [](std::size_t i, std::size_t, std::size_t) { return float(i * 10); });
  DicomWriteOptions o;
  o.windowCenter = 40;
  o.windowWidth = 80;
  writeDicomSeries(volume, folder / "with", o);
  const DisplayVolume with = loadDisplayVolume(folder / "with");
  ASSERT_TRUE(with.dicomWindow.has_value());
  EXPECT_DOUBLE_EQ(with.dicomWindow->lo, 0);
  EXPECT_DOUBLE_EQ(with.dicomWindow->hi, 80);
  EXPECT_DOUBLE_EQ(defaultWindow(with).hi, 80);
  DicomWriteOptions plain;
  writeDicomSeries(volume, folder / "without", plain);
  const DisplayVolume without = loadDisplayVolume(folder / "without");
  EXPECT_FALSE(without.dicomWindow.has_value());
  EXPECT_DOUBLE_EQ(defaultWindow(without).lo, 0); // the value range
  EXPECT_DOUBLE_EQ(defaultWindow(without).hi, 70);
}

TEST(SliceDisplay, The_module_shows_the_T2_through_its_transform_and_the_readout_lists_every_series) {
  TumorComparison module;
  const ImageF t1 = test::makeVolume(t1Grid(), [](std::size_t i, std::size_t, std::size_t) { return float(i); });
  ImageU8 index(t1Grid(), 0);
  index.at(20, 20, 4) = 1;
  module.load(t1, index);
  // A T2 on its own grid, displaced by (3, 0, 0): its value is its world x times 2.
  TumorComparison::SeriesVolume t2;
  t2.kind = SeriesT2;
  const Geometry t2Grid = test::makeGeometry(50, 50, 12, glm::dvec3(1.0), glm::dvec3(-5, -5, -2));
  t2.volume.image = test::makeVolume(t2Grid, [&](std::size_t i, std::size_t, std::size_t) { return float(2 * t2Grid.indexToWorld(glm::dvec3(double(i), 0, 0)).x); });
  t2.fromReference.translation = glm::dvec3(3, 0, 0);
  module.addSeries(std::move(t2));
  TumorComparison::SeriesVolume pet;
  pet.kind = SeriesPet;
  pet.volume.image = test::makeVolume(t1Grid(), [](std::size_t, std::size_t, std::size_t) { return 2.5f; });
  pet.volume.suv = true;
  pet.volume.unit = "SUV";
  module.addSeries(std::move(pet));
  const TumorComparison::PointValue v = module.valueAt(glm::dvec3(12, 20, 4));
  ASSERT_EQ(v.series.size(), 3u);
  EXPECT_EQ(v.series[0].name, "T1");
  EXPECT_FLOAT_EQ(v.series[0].value, 12.f);
  EXPECT_EQ(v.series[1].name, "T2");
  EXPECT_FLOAT_EQ(v.series[1].value, 2.f * 15.f); // reference x 12 is T2 x 15
  EXPECT_EQ(v.series[2].unit, "SUV");
  EXPECT_FLOAT_EQ(v.series[2].value, 2.5f);
  // The T2 as background, in its own window: the grey at reference x is 2 (x + 3) / 100.
  module.setBackground(SliceBackground::T2);
  module.setWindow(0, 100);
  module.setCursor(glm::dvec3(0, 0, 4));
  module.setLens(glm::dvec3(0, 0, 500), 1); // far from the slice: no lens circle on it
  module.setMaskOpacity(0);
  const SliceResult slice = module.renderSlice(SliceAxis::Axial);
  EXPECT_EQ(slice.grid.width, 40); // the plane still covers the reference
  for (int u : {0, 10, 30}) EXPECT_NEAR(pixel(slice.image, u, 5).x, std::min(1.0, 2.0 * (u + 3) / 100.0) * 255, 1.0) << u;
  EXPECT_EQ(module.backgroundKind(), SeriesT2);
  EXPECT_DOUBLE_EQ(module.window(SeriesT1).hi, 39); // the T1's own window is untouched
}
