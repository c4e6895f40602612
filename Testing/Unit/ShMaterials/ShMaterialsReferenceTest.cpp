// The brute-force reference of sh-materials (Rendering/Reference/ShMaterialsReference.h)
// against closed forms, the model against it, and the Radiance .hdr probes it reads.
#include "Fixtures/TestFixtures.h"

#include "Bench/AccuracyTruth.h"
#include "Core/Error.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/Illumination/ShMaterials/ProbeImage.h"
#include "Rendering/Illumination/ShMaterials/RgbeImage.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/AnalyticScenes.h"
#include "Rendering/Reference/ReferenceRenderer.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

using namespace tv;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Flat RGBE pixels: one shared exponent per pixel, so (1, 0.5, 0.25) is (128, 64, 32, 129) exactly.
std::string rgbeFile(int width, int height, const std::function<std::array<unsigned char, 4>(int x, int y)>& pixel) {
  std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (unsigned char b : pixel(x, y)) bytes.push_back(char(b));
  return bytes;
}

/// A sky of radiance (1, 0.5, 0.25) over a ground of 0.25, split at the horizon, 16 x 8.
std::string skyGroundHdr() {
  return rgbeFile(16, 8, [](int, int y) { return y < 4 ? std::array<unsigned char, 4>{128, 64, 32, 129} : std::array<unsigned char, 4>{128, 128, 128, 127}; });
}

/// Material behind a plane through the box centre with outward unit normal `n` (world =
/// index, 1 mm voxels), seen head-on along -n by a narrow camera; the headlight is the light.
/// The value falls linearly across the plane (50 - 5 d at signed distance d, within 0..100)
/// and the TF's opacity is linear in the value (colour 0.9): trilinear interpolation and the
/// central differences of the opacity gradient are exact for it, so the normal is n exactly
/// wherever the rays stop (a sharp edge would turn it toward the grid's axes).
struct PlaneScene {
  ImageF volume;
  RenderRequest request;
  explicit PlaneScene(const glm::dvec3& n) {
    const glm::dvec3 c(15.5);
    volume = test::makeVolume(test::makeGeometry(32, 32, 32), [&](std::size_t i, std::size_t j, std::size_t k) {
      return float(std::clamp(50.0 - 5.0 * glm::dot(glm::dvec3(i, j, k) - c, n), 0.0, 100.0));
    });
    request.volume = &volume;
    request.model = IlluminationModel::ShMaterials;
    request.transferFunction.color = {{0, glm::dvec3(0.9)}};
    request.transferFunction.opacity = {{0, 0.0}, {100, 1.0}};
    request.camera.eye = c + 200.0 * n;
    request.camera.target = c;
    request.camera.up = std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    request.camera.verticalFieldOfViewDeg = 3;
    request.width = request.height = 8;
    request.lights = {RenderLight{}};
    request.shMaterials.rayLengthMm = 0; // nothing occludes: the integral of M Li alone
  }
  /// The mean light factor (colour / opacity / 0.9) over the pixels that turned opaque, and their spread.
  std::pair<glm::dvec3, double> factor(const reference::ReferenceSettings& s) const {
    const RenderResult image = reference::renderReference(request, s);
    glm::dvec3 sum(0.0), lo(1e9), hi(-1e9);
    int n = 0;
    for (const glm::vec4& c : image.color) {
      if (c.a < 0.99f) continue;
      const glm::dvec3 f = glm::dvec3(c) / double(c.a) / 0.9;
      sum += f;
      lo = glm::min(lo, f);
      hi = glm::max(hi, f);
      ++n;
    }
    EXPECT_GT(n, 32) << "the plane fills the image";
    const glm::dvec3 spread = hi - lo;
    return {sum / double(std::max(n, 1)), std::max({spread.x, spread.y, spread.z})};
  }
};

reference::ReferenceSettings directions(int n) {
  reference::ReferenceSettings s;
  s.directions = n;
  return s;
}

} // namespace

TEST(ShMaterialsReference, A_Lambert_plane_facing_the_disk_light_reflects_the_closed_form) {
  PlaneScene scene(glm::normalize(glm::dvec3(0.3, -1.0, 0.2)));
  scene.request.shMaterials.lightRadiusDeg = 30;
  // A hard cap of radius r and radiance (1 - a) / (2 (1 - cos r)) (unit power times pi) seen
  // by cos / pi about its axis gives (1 - a) sin^2 r / (2 (1 - cos r)) = (1 - a)(1 + cos r) / 2,
  // plus the uniform ambient a (the white Lambert of a TF without materials).
  const double a = scene.request.phong.ambient, c = std::cos(kPi / 6);
  const double expected = (1 - a) * (1 + c) / 2 + a;
  const auto [f, spread] = scene.factor(directions(256));
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(f[ch], expected, 0.01) << ch;
  EXPECT_LT(spread, 0.03); // lattice noise per pixel
}

TEST(ShMaterialsReference, A_Lambert_plane_under_a_sky_over_ground_probe_sees_the_cosine_weighted_halves) {
  test::TempFolder folder;
  const std::string probe = folder / "sky-ground.hdr";
  std::ofstream(probe, std::ios::binary) << skyGroundHdr();
  const glm::dvec3 sky(1.0, 0.5, 0.25), ground(0.25);
  for (const double tilt : {0.0, 60.0, 120.0}) {
    SCOPED_TRACE(tilt);
    const double t = glm::radians(tilt);
    PlaneScene scene(glm::dvec3(std::sin(t), 0.0, std::cos(t)));
    scene.request.shMaterials.probePath = probe;
    // The clamped cosine about a normal at angle t from the zenith puts (1 + cos t) / 2 of its
    // weight on the upper hemisphere.
    const glm::dvec3 expected = sky * ((1 + std::cos(t)) / 2) + ground * ((1 - std::cos(t)) / 2);
    const auto [f, spread] = scene.factor(directions(1024));
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(f[ch], expected[ch], 0.01) << ch;
    EXPECT_LT(spread, 0.05);
  }
}

TEST(ShMaterialsReference, Turning_the_probe_turns_the_light_it_reads) {
  // Bright toward +x (columns with cos phi > 0), dark toward -x: a plane facing +x is lit,
  // and after a half turn about +z the same plane is dark.
  test::TempFolder folder;
  const std::string probe = folder / "east.hdr";
  std::ofstream(probe, std::ios::binary) << rgbeFile(16, 8, [](int x, int) {
    return std::cos(2 * kPi * (x + 0.5) / 16) > 0 ? std::array<unsigned char, 4>{128, 128, 128, 129} : std::array<unsigned char, 4>{0, 0, 0, 0};
  });
  PlaneScene scene(glm::dvec3(1, 0, 0));
  scene.request.shMaterials.probePath = probe;
  EXPECT_NEAR(scene.factor(directions(512)).first.x, 1.0, 0.02); // all of the lit hemisphere
  scene.request.shMaterials.probeRotationDeg = 180;
  EXPECT_NEAR(scene.factor(directions(512)).first.x, 0.0, 0.02);
}

TEST(ShMaterialsReference, Unoccluded_and_without_ambient_the_model_nears_the_reference_as_bands_rise) {
  // Ray length 0 and no ambient: Lmi Li / Li is 1 for the model (the disk is in front), so
  // the model is the SH product of the Lambert lobe and the disk, whose truncation error the
  // reference (the same integral, direction by direction) shows falling with the bands.
  PlaneScene scene(glm::normalize(glm::dvec3(0.3, -1.0, 0.2)));
  scene.request.shMaterials.lightRadiusDeg = 30;
  scene.request.phong.ambient = 0;
  const RenderResult truth = reference::renderReference(scene.request, directions(256));
  std::vector<double> errors;
  for (int bands = 1; bands <= 4; ++bands) {
    scene.request.shMaterials.bands = bands;
    EffectGraph graph;
    errors.push_back(reference::rmse(renderVolume(scene.request, graph), truth));
  }
  // Measured: 0.62, 0.18, 0.002, 0.05 for 1..4 bands (the fourth band adds the ringing of the
  // disk and of the acceptance cone of Lmi; the Lambert lobe has no band 3).
  EXPECT_GT(errors[0], 2 * errors[1]);
  EXPECT_GT(errors[1], 2 * errors[2]);
  EXPECT_LT(errors[3], 0.5 * errors[1]);
  EXPECT_LT(errors[3], 0.08);
}

TEST(ShMaterialsReference, The_model_at_converged_settings_is_within_a_stated_error_of_the_reference) {
  const glm::dvec3 c(19.5);
  const ImageF ball = test::makeVolume(test::makeGeometry(40, 40, 40), [&](std::size_t i, std::size_t j, std::size_t k) {
    return float(std::clamp(50.0 - 10.0 * (glm::length(glm::dvec3(i, j, k) - c) - 12.0), 0.0, 100.0));
  });
  RenderRequest r;
  r.volume = &ball;
  r.transferFunction.color = {{0, glm::dvec3(0.9)}};
  r.transferFunction.opacity = {{0, 0.0}, {100, 1.0}};
  r.camera = Camera::orbit(c, 140, 20, 10);
  r.lights = {RenderLight{-30, 30, glm::dvec3(1.0), 1.0}};
  r.model = IlluminationModel::ShMaterials;
  r.width = r.height = 32;
  modelInfo(r.model).converge(r);
  const RenderResult truth = reference::renderReference(r, {128, 0.5, 0.5, 1});
  const double noise = reference::rmse(truth, reference::renderReference(r, {128, 0.5, 0.5, 7})) / std::sqrt(2.0);
  EffectGraph graph;
  const double error = reference::rmse(renderVolume(r, graph), truth);
  // Measured 0.094 (noise 0.0002): the model is about 1.6 times brighter on this soft shell, as
  // it reads Lmi a grid spacing outside the sample and its rays start a voxel further out, so
  // the shell's outer millimetres do not shade it (the sky and studio probes: 0.066, 0.028).
  EXPECT_LT(noise, 0.002);
  EXPECT_LT(error, 0.12);
  EXPECT_GT(error, 10 * noise); // the figure is the model's error, not the reference's noise
}

TEST(ShMaterialsReference, The_truth_bench_measures_sh_materials_with_one_reference_per_probe) {
  PlaneScene scene(glm::dvec3(0, 0, 1));
  bench::TruthReferences references(bench::TruthSettings{{16, 0.5, 0.5, 1}});
  EffectGraph graph;
  const RenderResult image = renderVolume(scene.request, graph);
  EXPECT_TRUE(std::isfinite(references.rmseAgainstTruth(scene.request, image)));
  scene.request.shMaterials.bands = 2; // a quality knob: the same reference
  references.rmseAgainstTruth(scene.request, image);
  EXPECT_EQ(references.references().size(), 1u);
  scene.request.shMaterials.probe = 1; // another probe: another reference
  EXPECT_TRUE(std::isfinite(references.rmseAgainstTruth(scene.request, image)));
  EXPECT_EQ(references.references().size(), 2u);
}

TEST(RgbeImage, Run_length_rows_decode_to_the_same_pixels_as_flat_ones_and_cut_files_are_errors) {
  // One row of 8: R plane as a run of 8 x 128, G as 8 literals, B as a run, E as a run of 129.
  std::string rle = "#?RGBE\n\n-Y 1 +X 8\n";
  rle += std::string("\x02\x02\x00\x08", 4);
  rle += std::string("\x88\x80", 2);
  rle += "\x08";
  for (int x = 0; x < 8; ++x) rle.push_back(char(16 * x));
  rle += std::string("\x88\x20", 2);
  rle += std::string("\x88\x81", 2);
  const RgbeImage image = RgbeImage::parse(rle, "rle.hdr");
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 1);
  for (int x = 0; x < 8; ++x) {
    EXPECT_FLOAT_EQ(image.rgb[std::size_t(3 * x)], 1.f);
    EXPECT_FLOAT_EQ(image.rgb[std::size_t(3 * x + 1)], float(16 * x) / 128.f);
    EXPECT_FLOAT_EQ(image.rgb[std::size_t(3 * x + 2)], 0.25f);
  }
  for (const std::size_t cut : {std::size_t(5), std::size_t(20), rle.size() - 1}) {
    try {
      RgbeImage::parse(rle.substr(0, cut), "cut.hdr");
      ADD_FAILURE() << "cut at " << cut;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.hdr"), std::string::npos);
    }
  }
}

TEST(ProbeImage, An_hdr_probe_projects_like_its_function_and_a_wrong_aspect_is_an_error_naming_the_file) {
  test::TempFolder folder;
  const std::string probe = folder / "sky-ground.hdr";
  std::ofstream(probe, std::ios::binary) << skyGroundHdr();
  const LightProbe p = LightProbe::load(probe);
  // c_00 = integral of L Y_00 = (2 pi sky + 2 pi ground) / (2 sqrt(pi)).
  EXPECT_NEAR(p.rgb[0][0], (2 * kPi * 1.0 + 2 * kPi * 0.25) / (2 * std::sqrt(kPi)), 1e-6);
  EXPECT_NEAR(p.rgb[2][0], (2 * kPi * 0.25 + 2 * kPi * 0.25) / (2 * std::sqrt(kPi)), 1e-6);
  const std::string square = folder / "square.hdr";
  std::ofstream(square, std::ios::binary) << rgbeFile(8, 8, [](int, int) { return std::array<unsigned char, 4>{128, 128, 128, 129}; });
  try {
    ProbeImage::load(square);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(square), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("8 x 8"), std::string::npos);
  }
}
