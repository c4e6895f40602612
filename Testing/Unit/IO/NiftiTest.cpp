// NIfTI through ITK: RAS on disk, LPS in memory, and nothing else changes.
#include "Fixtures/TestFixtures.h"

#include "Core/Error.h"
#include "IO/NiftiIO.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace tv;

TEST(Nifti, An_oblique_float_volume_round_trips_with_its_geometry_and_voxels) {
  const Geometry g = test::makeGeometry(5, 6, 7, {0.7, 1.3, 2.1}, {12, -34, 56}, test::rotation(33, {1, 2, 3}));
  const ImageF image = test::makeVolume(g, [](std::size_t i, std::size_t j, std::size_t k) { return float(i) - 0.25f * float(j * k); });
  test::TempFolder folder;
  for (const char* name : {"a.nii", "a.nii.gz"}) {
    writeNifti(image, folder / name);
    const ImageF back = readNiftiFloat(folder / name);
    EXPECT_EQ(back.voxels, image.voxels);
    EXPECT_TRUE(back.geometry.sameGrid(g, 1e-5)) << name;
  }
}

TEST(Nifti, The_file_holds_RAS_coordinates_of_the_LPS_image) {
  // An LPS point (x, y, z) is (-x, -y, z) in RAS: read the sform rows of the written
  // header directly (NIfTI-1: srow_x at byte 280, three rows of four floats).
  const Geometry g = test::makeGeometry(2, 2, 2, {1, 2, 3}, {10, 20, 30});
  test::TempFolder folder;
  const std::string path = folder / "ras.nii";
  writeNifti(ImageF(g, 0.0f), path);
  std::ifstream in(path, std::ios::binary);
  float srow[12];
  in.seekg(280);
  in.read(reinterpret_cast<char*>(srow), sizeof srow);
  ASSERT_TRUE(in.good());
  // Translation column: RAS origin = (-10, -20, 30).
  EXPECT_NEAR(srow[3], -10.0f, 1e-4);
  EXPECT_NEAR(srow[7], -20.0f, 1e-4);
  EXPECT_NEAR(srow[11], 30.0f, 1e-4);
  // Axis i of LPS +x (spacing 1) is RAS -x.
  EXPECT_NEAR(srow[0], -1.0f, 1e-5);
  EXPECT_NEAR(srow[5], -2.0f, 1e-5);
  EXPECT_NEAR(srow[10], 3.0f, 1e-5);
}

TEST(Nifti, A_mask_round_trips_as_uint8) {
  const Geometry g = test::makeGeometry(4, 3, 2);
  ImageU8 mask(g, 0);
  mask.at(1, 2, 1) = 1;
  mask.at(3, 0, 0) = 37;
  test::TempFolder folder;
  writeNifti(mask, folder / "m.nii.gz");
  std::string type;
  readNiftiGeometry(folder / "m.nii.gz", &type);
  EXPECT_EQ(type, "unsigned_char");
  EXPECT_EQ(readNiftiMask(folder / "m.nii.gz").voxels, mask.voxels);
}

TEST(Nifti, A_failed_write_leaves_no_file_behind) {
  test::TempFolder folder;
  EXPECT_THROW(writeNifti(ImageF(test::makeGeometry(2, 2, 2), 0.f), folder / "missing-sub/x.nii.gz"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(Nifti, A_cancel_during_the_write_leaves_no_file_and_an_old_one_intact) {
  test::TempFolder folder;
  const std::string path = folder / "x.nii.gz";
  writeNifti(ImageF(test::makeGeometry(2, 2, 2), 7.f), path);
  test::CancelAfter cancel;
  EXPECT_THROW(writeNifti(ImageF(test::makeGeometry(3, 3, 3), 1.f), path, {}, cancel), Cancelled);
  EXPECT_EQ(readNiftiFloat(path).voxels, ImageF(test::makeGeometry(2, 2, 2), 7.f).voxels);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u); // no temporary left beside it
}
