// Material functions of sh-materials against analytic SH coefficients and the dipole's closed form.
#include "Core/Error.h"
#include "Rendering/Illumination/ShMaterials/Material.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

namespace {
constexpr double kPi = 3.14159265358979323846;

TransferFunction::Material material(const std::string& type, std::map<std::string, double> parameters = {}) {
  TransferFunction::Material m;
  m.lo = 0;
  m.hi = 1;
  m.type = type;
  m.parameters = std::move(parameters);
  return m;
}
} // namespace

TEST(Material, Lambert_projects_to_the_analytic_clamped_cosine_coefficients_with_1250_samples) {
  // max(0, cos theta) / pi: zonal, z_0 = sqrt(pi) / 2 / pi, z_1 = sqrt(pi / 3) / pi, z_2 = sqrt(5 pi) / 8 / pi, z_3 = 0.
  LobeAxis axis;
  const sh::Coefficients c = projectLobe(lobeOf(material("lambert"), axis), 1250);
  EXPECT_EQ(axis, LobeAxis::Normal);
  const double expected[4] = {std::sqrt(kPi) / 2 / kPi, std::sqrt(kPi / 3) / kPi, std::sqrt(5 * kPi) / 8 / kPi, 0};
  for (int l = 0; l < 4; ++l) {
    EXPECT_NEAR(c[std::size_t(sh::index(l, 0))], expected[l], 2e-3) << l;
    for (int m = -l; m <= l; ++m) {
      if (m != 0) {
        EXPECT_NEAR(c[std::size_t(sh::index(l, m))], 0.0, 2e-3) << l << "," << m;
      }
    }
  }
}

TEST(Material, Henyey_Greenstein_with_g_0_is_isotropic_and_with_g_half_has_coefficients_g_to_the_l) {
  LobeAxis axis;
  const sh::Coefficients iso = projectLobe(lobeOf(material("henyey-greenstein", {{"g", 0.0}}), axis), 1250);
  EXPECT_EQ(axis, LobeAxis::View);
  EXPECT_NEAR(iso[0], 1.0 / (4 * kPi) * 2 * std::sqrt(kPi), 1e-9);
  for (int k = 1; k < 16; ++k) EXPECT_NEAR(iso[std::size_t(k)], 0.0, 1e-4) << k; // the lattice's own quadrature error
  // p = sum_l (2l + 1) / 4 pi g^l P_l, so z_l = g^l sqrt((2l + 1) / 4 pi).
  const sh::Coefficients half = projectLobe(lobeOf(material("henyey-greenstein", {{"g", 0.5}}), axis), 1250);
  for (int l = 0; l < 4; ++l) EXPECT_NEAR(half[std::size_t(sh::index(l, 0))], std::pow(0.5, l) * std::sqrt((2 * l + 1) / (4 * kPi)), 2e-3) << l;
}

TEST(Material, Every_lobe_reflects_at_most_what_arrives_and_a_normalised_Phong_lobe_reflects_it_all) {
  // Under a uniform unit radiance the reflected radiance is band[0] * Y_00 * 2 sqrt(pi) = band[0] / (2 sqrt(pi)) * 2 sqrt(pi).
  TransferFunction tf;
  tf.materials = {material("phong", {{"exponent", 16}}), material("ward", {{"roughness", 0.3}}), material("lambert"),
                  material("henyey-greenstein", {{"g", 0.7}})};
  const std::vector<ProjectedMaterial> p = projectMaterials(tf, 1250);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0].band[0], 1.0, 0.01);             // (n + 1) / 2 pi cos^n integrates to 1
  EXPECT_LE(p[1].band[0], 1.01);                    // Ward: energy at most 1
  EXPECT_NEAR(p[2].band[0], 1.0, 0.01);             // Lambert: cos / pi integrates to 1
  EXPECT_NEAR(p[3].band[0], 1.0, 0.01);             // a phase function integrates to 1
  EXPECT_EQ(p[0].axis, LobeAxis::Mirror);
  EXPECT_GT(p[0].band[2], p[2].band[2]);            // the sharper lobe keeps more of band 2
}

TEST(Material, The_zonal_rotation_to_an_axis_equals_the_general_SH_rotation) {
  LobeAxis axis;
  const sh::Coefficients lobe = projectLobe(lobeOf(material("phong", {{"exponent", 8}}), axis), 1250);
  TransferFunction tf;
  tf.materials = {material("phong", {{"exponent", 8}})};
  const ProjectedMaterial p = projectMaterials(tf, 1250).front();
  const glm::dvec3 a = glm::normalize(glm::dvec3(0.6, -0.3, 0.4));
  const glm::dvec3 u = glm::normalize(glm::cross(a, glm::dvec3(0, 0, 1))), v = glm::cross(a, u);
  const sh::Coefficients general = sh::Rotation(glm::dmat3(u, v, a)).apply(lobe);
  const sh::Coefficients y = sh::evaluate(a);
  for (int l = 0; l < 4; ++l)
    for (int m = -l; m <= l; ++m)
      EXPECT_NEAR(p.band[std::size_t(l)] * y[std::size_t(sh::index(l, m))], general[std::size_t(sh::index(l, m))], 1e-3) << l << "," << m;
}

TEST(Material, The_dipole_profile_integrates_over_the_plane_to_the_total_diffuse_reflectance) {
  for (const char* name : {"skin1", "marble", "ketchup", "wholemilk"}) {
    const DipoleMedium& m = dipoleMedia()[std::size_t(dipoleMediumIndex(name))];
    glm::dvec3 sum(0.0);
    // 2 pi r Rd(r) dr on a log-spaced midpoint rule from 1e-5 to 1000 mm.
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double r0 = 1e-5 * std::pow(1e8, double(i) / n), r1 = 1e-5 * std::pow(1e8, double(i + 1) / n), r = 0.5 * (r0 + r1);
      sum += 2 * kPi * r * dipoleProfile(m, r) * (r1 - r0);
    }
    const glm::dvec3 total = dipoleTotalReflectance(m);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], total[c], 0.01 * total[c]) << name << " " << c;
  }
  // Skin lets red travel furthest: at 2 mm, red's profile relative to its peak exceeds blue's.
  const DipoleMedium& skin = dipoleMedia()[std::size_t(dipoleMediumIndex("skin1"))];
  const glm::dvec3 near = dipoleProfile(skin, 0.01), far = dipoleProfile(skin, 2.0);
  EXPECT_GT(far.r / near.r, 10 * far.b / near.b);
}

TEST(Material, Bad_material_parameters_are_input_errors_naming_the_material) {
  TransferFunction tf;
  tf.materials = {material("phong", {{"exponant", 8}})};
  EXPECT_THROW(projectMaterials(tf, 100), InputError);
  tf.materials = {material("henyey-greenstein", {{"g", 1.5}})};
  EXPECT_THROW(projectMaterials(tf, 100), InputError);
  tf.materials = {material("lambert")};
  tf.materials[0].medium = "jelly";
  EXPECT_THROW(projectMaterials(tf, 100), InputError);
}

TEST(Material, The_TF_JSON_materials_read_back_from_toJson_and_leave_the_TF_fingerprint_alone) {
  const std::string json = R"({"color": [[0, 1, 1, 1]], "opacity": [[0, 0], [1, 1]],
    "materials": [{"range": [0.2, 0.6], "type": "phong", "exponent": 20, "medium": "skin1"},
                  {"range": [0.6, 1], "type": "lambert", "albedo": 0.5}]})";
  const TransferFunction tf = TransferFunction::fromJson(json, "test.json");
  ASSERT_EQ(tf.materials.size(), 2u);
  EXPECT_EQ(tf.materials[0].medium, "skin1");
  EXPECT_DOUBLE_EQ(tf.materials[0].parameters.at("exponent"), 20);
  const TransferFunction back = TransferFunction::fromJson(tf.toJson(), "again.json");
  EXPECT_EQ(back.materialsFingerprint(), tf.materialsFingerprint());
  TransferFunction plain = tf;
  plain.materials.clear();
  EXPECT_EQ(plain.fingerprint(), tf.fingerprint());
  EXPECT_NE(plain.materialsFingerprint(), tf.materialsFingerprint());
  EXPECT_THROW(TransferFunction::fromJson(R"({"opacity": [[0, 1]], "materials": [{"range": [1, 0], "type": "phong"}]})", "x.json"), InputError);
  EXPECT_THROW(TransferFunction::fromJson(R"({"opacity": [[0, 1]], "materials": [{"range": [0, 1], "type": "glass"}]})", "x.json"), InputError);
  try {
    TransferFunction::fromJson(R"({"opacity": [[0, 1]], "materials": [{"range": [0, 1], "type": "lambert", "medium": "jelly"}]})", "y.json");
    FAIL() << "an unknown medium is read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.subject(), "y.json");
    EXPECT_NE(std::string(e.what()).find("jelly"), std::string::npos);
  }
}
