// Geometry, rigid transforms, ITK transform files, resampling and deterministic UIDs.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "Core/Geometry.h"
#include "Core/Resampling.h"
#include "Core/RigidTransform.h"
#include "IO/DicomUid.h"

#include <itkEuler3DTransform.h>
#include <gtest/gtest.h>

#include <regex>

using namespace tv;

TEST(Geometry, World_and_index_coordinates_are_inverse) {
  const Geometry g = test::makeGeometry(10, 10, 10, {0.5, 2, 3}, {1, -2, 3}, test::rotation(40, {1, 1, 1}));
  const glm::dvec3 ijk(1.5, 7.25, -2);
  EXPECT_NEAR(glm::length(g.worldToIndex(g.indexToWorld(ijk)) - ijk), 0.0, 1e-12);
}

TEST(RigidTransform, Euler_angles_match_ITKs_Euler3DTransform) {
  const glm::dvec3 angles(0.1, -0.2, 0.3), center(5, -6, 7), translation(1, 2, 3);
  auto itkTransform = itk::Euler3DTransform<double>::New();
  itk::Euler3DTransform<double>::InputPointType c;
  itk::Euler3DTransform<double>::OutputVectorType t;
  for (int a = 0; a < 3; ++a) {
    c[a] = center[a];
    t[a] = translation[a];
  }
  itkTransform->SetCenter(c);
  itkTransform->SetRotation(angles.x, angles.y, angles.z);
  itkTransform->SetTranslation(t);
  const RigidTransform ours = RigidTransform::fromEuler(angles, center, translation);
  const glm::dvec3 p(10, 20, -30);
  itk::Euler3DTransform<double>::InputPointType ip;
  for (int a = 0; a < 3; ++a) ip[a] = p[a];
  const auto q = itkTransform->TransformPoint(ip);
  const glm::dvec3 mine = ours.apply(p);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(mine[a], q[a], 1e-12);
}

TEST(RigidTransform, Inverse_and_composition_agree_with_applying_in_turn) {
  const RigidTransform a = RigidTransform::fromEuler({0.2, 0.1, -0.4}, {1, 2, 3}, {4, 5, 6});
  const RigidTransform b = RigidTransform::fromEuler({-0.3, 0.5, 0.1}, {0, 0, 0}, {-1, 0, 2});
  const glm::dvec3 p(3, -7, 11);
  EXPECT_NEAR(glm::length(a.then(b).apply(p) - b.apply(a.apply(p))), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(a.inverse().apply(a.apply(p)) - p), 0.0, 1e-12);
}

TEST(RigidTransform, ITK_transform_files_round_trip) {
  const RigidTransform t = RigidTransform::fromEuler({0.05, -0.02, 0.03}, {90, 125, -71}, {3, -2, 1.5});
  test::TempFolder folder;
  for (const char* name : {"t.tfm", "t.h5"}) {
    writeItkTransform(t, folder / name);
    const RigidTransform back = readItkTransform(folder / name);
    const glm::dvec3 p(12, 34, 56);
    EXPECT_NEAR(glm::length(back.apply(p) - t.apply(p)), 0.0, 1e-9) << name;
  }
  EXPECT_THROW(readItkTransform(folder / "absent.tfm"), InputError);
}

TEST(DicomUid, Uids_are_deterministic_distinct_and_valid) {
  const std::string a = uidFromSeed("patient/series/1"), b = uidFromSeed("patient/series/2");
  EXPECT_EQ(a, uidFromSeed("patient/series/1"));
  EXPECT_NE(a, b);
  EXPECT_LE(a.size(), 64u); // PS3.5 9.1: at most 64 characters
  EXPECT_TRUE(std::regex_match(a, std::regex("2\\.25\\.[1-9][0-9]*")));
}

TEST(Resampling, A_cancel_stops_ITKs_resampler_with_Cancelled) {
  // Issue 14: register's resampling step ignored Ctrl-C. ITK polls its abort flag between
  // chunks; the progress observer sets it.
  const ImageF input(test::makeGeometry(32, 32, 32), 1.f);
  test::CancelAfter cancel;
  EXPECT_THROW(resampleLinear(input, input.geometry, RigidTransform{}, 0.f, cancel), Cancelled);
  EXPECT_EQ(resampleLinear(input, input.geometry, RigidTransform{}).voxels, input.voxels);
}
