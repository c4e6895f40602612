// The shared geometry helpers: Geometry::centre, the one box type, the glm <-> ITK matrix
// helper and the framing camera.
#include "Fixtures/TestFixtures.h"

#include "Core/ItkMatrix.h"
#include "Core/VoxelBox.h"
#include "Rendering/FramingCamera.h"

#include <itkEuler3DTransform.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace tv;

TEST(Geometry, Centre_is_halfway_between_the_first_and_the_last_voxel_centre) {
  // Axes permuted and flipped: i along -y, j along +z, k along -x (mm per index 2, 3, 4).
  Geometry g = test::makeGeometry(11, 21, 5, {2, 3, 4}, {10, 20, 30});
  g.direction = glm::dmat3(glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0));
  // Last voxel centre: origin + 10*2 along -y, 20*3 along +z, 4*4 along -x = (-6, 0, 90).
  const glm::dvec3 expected = 0.5 * (glm::dvec3(10, 20, 30) + glm::dvec3(-6, 0, 90));
  EXPECT_NEAR(glm::length(g.centre() - expected), 0.0, 1e-12);
}

TEST(VoxelBox, Box_of_set_voxels_grows_by_the_margin_and_stops_at_the_grid) {
  ImageU8 mask(test::makeGeometry(10, 8, 6), 0);
  mask.at(1, 2, 3) = 1;
  mask.at(4, 7, 5) = 9;
  const VoxelBox tight = boundingBox(mask);
  EXPECT_EQ(tight.lo, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(tight.hi, (std::array<int, 3>{4, 7, 5}));
  const VoxelBox grown = boundingBox(mask, 2);
  EXPECT_EQ(grown.lo, (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(grown.hi, (std::array<int, 3>{6, 7, 5}));
  ImageU8 second(mask.geometry, 0);
  second.at(9, 0, 0) = 1;
  const VoxelBox both = boundingBox(mask, 0, &second);
  EXPECT_EQ(both.lo, (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(both.hi, (std::array<int, 3>{9, 7, 5}));
  // By bits: 9 = bits 0 and 3, 1 = bit 0.
  const VoxelBox bit3 = boundingBoxOf(mask, 8);
  EXPECT_EQ(bit3.lo, (std::array<int, 3>{4, 7, 5}));
  EXPECT_EQ(bit3.hi, (std::array<int, 3>{4, 7, 5}));
  EXPECT_TRUE(boundingBoxOf(mask, 4).empty());
  EXPECT_TRUE(boundingBox(ImageU8(mask.geometry, 0), 3).empty());
}

TEST(ItkMatrix, Glm_and_ITK_matrices_map_vectors_alike_and_transforms_round_trip) {
  const glm::dmat3 m(glm::dvec3(1, 2, 3), glm::dvec3(4, 5, 6), glm::dvec3(7, 8, 10)); // columns
  const itk::Matrix<double, 3, 3> im = toItkMatrix(m);
  EXPECT_EQ(im(0, 1), 4.0) << "row 0, column 1 = the first component of glm's second column";
  EXPECT_EQ(im(2, 0), 3.0);
  itk::Vector<double, 3> v;
  v[0] = 1, v[1] = -2, v[2] = 0.5;
  const itk::Vector<double, 3> iv = im * v;
  const glm::dvec3 gv = m * glm::dvec3(1, -2, 0.5);
  for (unsigned a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(iv[a], gv[int(a)]);
  EXPECT_EQ(toGlmMatrix(im), m);

  // An ITK Euler transform about a centre, read back as matrix + offset, moves points as ITK does.
  auto euler = itk::Euler3DTransform<double>::New();
  itk::Euler3DTransform<double>::InputPointType centre;
  itk::Euler3DTransform<double>::OutputVectorType translation;
  for (unsigned a = 0; a < 3; ++a) centre[a] = 5.0 * a - 3, translation[a] = 1.5 - a;
  euler->SetCenter(centre);
  euler->SetRotation(0.2, -0.1, 0.4);
  euler->SetTranslation(translation);
  const RigidTransform ours = rigidTransformOf(*euler);
  itk::Point<double, 3> p;
  p[0] = 10, p[1] = -20, p[2] = 30;
  const auto q = euler->TransformPoint(p);
  const glm::dvec3 mine = ours.apply(glm::dvec3(10, -20, 30));
  for (unsigned a = 0; a < 3; ++a) EXPECT_NEAR(mine[int(a)], q[a], 1e-9);
  const auto back = toItkAffine(ours)->TransformPoint(p);
  for (unsigned a = 0; a < 3; ++a) EXPECT_NEAR(back[a], q[a], 1e-9);
}

TEST(FramingCamera, Looks_at_the_centre_from_where_the_bounding_sphere_fills_the_field_of_view) {
  const Geometry g = test::makeGeometry(11, 21, 31); // extent 10 x 20 x 30 mm
  const double radius = 0.5 * std::sqrt(100.0 + 400.0 + 900.0);
  const Camera c = framingCamera(g, 0, 0);
  EXPECT_NEAR(glm::length(c.target - glm::dvec3(5, 10, 15)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(c.eye - c.target), radius / std::sin(15.0 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(c.verticalFieldOfViewDeg, 30.0);
  EXPECT_NEAR(glm::length(framingCamera(g, 40, 10, 2.0).eye - c.target), 0.5 * radius / std::sin(15.0 * M_PI / 180.0), 1e-9);
}
