// Each illumination model is one descriptor: the registry, the light policy the CLI, the lab
// and the bench share, and the effect graph's generic slot the descriptors declare into.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Lab/IlluminationLab.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

using namespace tv;

namespace {

ImageF ballVolume() {
  const Geometry g = test::makeGeometry(24, 24, 24);
  return test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) {
    return std::hypot(double(i) - 12, double(j) - 12, double(k) - 12) < 8 ? 100.f : 0.f;
  });
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(ModelDescriptor, Every_registered_model_has_a_unique_name_and_exactly_one_way_to_render) {
  std::set<std::string> names;
  std::set<int> ids;
  for (const ModelDescriptor& m : illuminationModels()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_TRUE(ids.insert(int(m.model)).second) << m.name;
    EXPECT_EQ(modelByName(m.name), m.model);
    EXPECT_EQ(int(!!m.resolve) + int(!!m.slicePlan) + int(!!m.castRays), 1) << m.name << ": resolve, slice plan or ray cast";
    EXPECT_EQ(m.slicing, m.slicePlan != nullptr) << m.name;
  }
  EXPECT_EQ(names.size(), 10u); // the thesis's seven models, sh-materials (its chapter 5), none and auto
  EXPECT_FALSE(modelByName("phong-typo"));
}

TEST(ModelDescriptor, Every_swept_knob_is_a_knob_of_its_model_and_every_value_lies_in_its_range) {
  int swept = 0;
  for (const ModelDescriptor& m : illuminationModels())
    for (const KnobSweep& sweep : m.sweep) {
      const ModelKnob* knob = nullptr;
      for (const ModelKnob* k : knobsOf(m.model))
        if (std::string(k->name) == sweep.name) knob = k;
      ASSERT_NE(knob, nullptr) << m.name << " sweeps " << sweep.name;
      for (double v : sweep.values) {
        EXPECT_GE(v, knob->lo) << m.name << " " << sweep.name;
        EXPECT_LE(v, knob->hi) << m.name << " " << sweep.name;
        if (knob->integral) {
          EXPECT_EQ(v, std::floor(v)) << m.name << " " << sweep.name;
        }
      }
      ++swept;
    }
  EXPECT_GT(swept, 0);
  EXPECT_TRUE(modelInfo(IlluminationModel::Auto).sweep.empty()); // auto stands for another model: not benched
}

TEST(ModelDescriptor, Only_the_models_that_precompute_lighting_in_the_volume_fix_their_light_in_the_scene) {
  std::set<std::string> fixed;
  for (const ModelDescriptor& m : illuminationModels())
    if (m.lightFixedInWorld) fixed.insert(m.name);
  EXPECT_EQ(fixed, (std::set<std::string>{"shadow-volume", "spherical-harmonics"}));
}

TEST(ModelDescriptor, A_scene_light_is_placed_where_the_reference_view_puts_it_and_a_camera_light_is_left_alone) {
  const Camera reference = Camera::orbit(glm::dvec3(0.0), 100, 30, 15);
  // Azimuth 90 at elevation 0 is the reference camera's right; a headlight its backward axis.
  const std::vector<RenderLight> lights{RenderLight{90, 0, glm::dvec3(1.0), 1.0}, RenderLight{}};
  const std::vector<RenderLight> scene = lightsFor(IlluminationModel::ShadowVolume, lights, reference);
  ASSERT_EQ(scene.size(), 2u);
  EXPECT_TRUE(scene[0].fixedInWorld);
  expectNear(scene[0].worldToLight, reference.right(), 1e-6);
  expectNear(scene[1].worldToLight, -reference.forward(), 1e-6);
  // Another camera sees the scene light where the reference put it.
  const Camera later = Camera::orbit(glm::dvec3(0.0), 100, 120, -20);
  expectNear(glm::dvec3(worldLights(scene, later)[0].toLight), reference.right(), 1e-6);
  for (IlluminationModel m : {IlluminationModel::Phong, IlluminationModel::HalfAngle, IlluminationModel::MultidirectionalOcclusion}) {
    const std::vector<RenderLight> camera = lightsFor(m, lights, reference);
    EXPECT_FALSE(camera[0].fixedInWorld) << modelInfo(m).name;
    expectNear(glm::dvec3(worldLights(camera, later)[0].toLight), later.right(), 1e-6);
  }
}

TEST(ModelDescriptor, The_lab_lights_each_model_by_its_descriptor_as_the_CLI_does) {
  IlluminationLab lab;
  lab.load(ballVolume());
  lab.azimuthDeg = 100; // away from the default view (30, 15) the scene light stays behind
  lab.lightAzimuthDeg = 90;
  lab.lightElevationDeg = 0;
  const RenderRequest phong = lab.request(IlluminationModel::Phong, 8, 8);
  const RenderRequest shadow = lab.request(IlluminationModel::ShadowVolume, 8, 8);
  // Phong's light turns with the camera: the current camera's right.
  expectNear(glm::dvec3(worldLights(phong.lights, phong.camera)[0].toLight), phong.camera.right(), 1e-6);
  // The shadow volume's stays where the default view put it.
  const Camera defaultView = Camera::orbit(phong.camera.target, 1.0, 30, 15);
  expectNear(glm::dvec3(worldLights(shadow.lights, shadow.camera)[0].toLight), defaultView.right(), 1e-6);
}

TEST(ModelDescriptor, The_lab_renders_auto_through_the_model_it_chooses) {
  IlluminationLab lab;
  lab.load(ballVolume());
  const RenderResult result = lab.render(IlluminationModel::Auto, 16, 16);
  EXPECT_NE(result.model, "auto");
  EXPECT_TRUE(modelByName(result.model)) << result.model;
  ASSERT_FALSE(result.notes.empty()); // why auto chose it
  double alpha = 0;
  for (const glm::vec4& c : result.color) alpha += c.a;
  EXPECT_GT(alpha, 0.0); // the ball is drawn
}

TEST(ModelDescriptor, Every_model_lit_by_its_policy_builds_something_first_and_nothing_across_an_orbit) {
  const ImageF ball = ballVolume();
  for (const ModelDescriptor& m : illuminationModels()) {
    RenderRequest r;
    r.volume = &ball;
    r.model = m.model;
    r.transferFunction.color = {{0, glm::dvec3(1.0)}};
    r.transferFunction.opacity = {{0, 0.0}, {50, 0.0}, {100, 0.8}};
    r.width = r.height = 16;
    r.halfAngle.slices = r.directionalOcclusion.slices = r.multidirectionalOcclusion.slices = 64;
    r.sphericalHarmonics.samples = 16;
    const Camera first = Camera::orbit(glm::dvec3(12), 100, 0, 15);
    r.lights = lightsFor(m.model, {RenderLight{30, 20, glm::dvec3(1.0), 1.0}}, first);
    EffectGraph graph;
    for (int frame = 0; frame < 3; ++frame) {
      r.camera = Camera::orbit(glm::dvec3(12), 100, frame * 60.0, 15);
      const RenderResult result = renderVolume(r, graph);
      if (frame == 0) EXPECT_FALSE(result.built.empty()) << m.name;
      else EXPECT_TRUE(result.built.empty()) << m.name << " frame " << frame << " built " << result.built.front();
    }
  }
}

TEST(EffectGraphSlot, A_slot_is_built_once_per_key_counted_and_its_bytes_held) {
  const ImageF ball = ballVolume();
  RenderRequest r;
  r.volume = &ball;
  EffectGraph graph;
  int calls = 0;
  auto build = [&] {
    ++calls;
    return std::vector<int>(100, calls);
  };
  auto bytes = [](const std::vector<int>& v) { return v.size() * sizeof(int); };
  std::vector<std::string> built;
  const std::size_t before = graph.cachedBytes();
  EXPECT_EQ(graph.cached<std::vector<int>>("test-slot", EffectGraph::keyOf(r, false, {1.0}), built, build, bytes)[0], 1);
  EXPECT_EQ(graph.cached<std::vector<int>>("test-slot", EffectGraph::keyOf(r, false, {1.0}), built, build, bytes)[0], 1);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(built, std::vector<std::string>{"test-slot"});
  EXPECT_EQ(graph.cachedBytes() - before, 100 * sizeof(int));
  // Another parameter, a TF dependence or another volume version: built again.
  EXPECT_EQ(graph.cached<std::vector<int>>("test-slot", EffectGraph::keyOf(r, false, {2.0}), built, build, bytes)[0], 2);
  EXPECT_EQ(graph.cached<std::vector<int>>("test-slot", EffectGraph::keyOf(r, true, {2.0}), built, build, bytes)[0], 3);
  r.volumeVersion = 1;
  EXPECT_EQ(graph.cached<std::vector<int>>("test-slot", EffectGraph::keyOf(r, true, {2.0}), built, build, bytes)[0], 4);
  EXPECT_EQ(graph.builds("test-slot"), 4);
  EXPECT_EQ(graph.builds("never-asked"), 0);
  EXPECT_EQ(graph.cachedBytes() - before, 100 * sizeof(int)); // one value held per slot
  // A name holds one type.
  EXPECT_THROW(graph.cached<std::vector<float>>("test-slot", EffectGraph::keyOf(r, true, {2.0}), built,
                                                [] { return std::vector<float>(); }, [](const std::vector<float>&) { return std::size_t(0); }),
               std::logic_error);
}

TEST(EffectGraphSlot, A_builder_that_throws_leaves_the_slot_to_be_built_by_the_next_frame) {
  const ImageF ball = ballVolume();
  RenderRequest r;
  r.volume = &ball;
  EffectGraph graph;
  std::vector<std::string> built;
  auto bytes = [](const int&) { return sizeof(int); };
  EXPECT_THROW(graph.cached<int>("test-slot", EffectGraph::keyOf(r, false), built, []() -> int { throw Cancelled(); }, bytes), Cancelled);
  EXPECT_EQ(graph.builds("test-slot"), 0);
  EXPECT_TRUE(built.empty());
  EXPECT_EQ(graph.cached<int>("test-slot", EffectGraph::keyOf(r, false), built, [] { return 7; }, bytes), 7);
  EXPECT_EQ(graph.builds("test-slot"), 1);
}
