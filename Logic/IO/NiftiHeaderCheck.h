#pragma once
/// Checks a NIfTI-1 file's header against itself and against the bytes the file really
/// holds, before ITK reads it. ITK 5.2's reader zero-fills a truncated file, treats pixdim
/// 0 as 1 mm, spins in SVD on an sform of 1e30 and aborts on non-finite matrices; the
/// header is read here by hand (nifti1.h's own struct) because ITK offers no way to ask
/// for the stored fields before it acts on them.
#include <glm/glm.hpp>

#include <string>

namespace tv {

/// What the reader needs to explain a refusal by ITK.
struct NiftiHeaderFacts {
  bool sformUsed = false;       ///< sform_code > 0
  glm::dvec3 sformTranslation{0.0};
  /// The sform's three columns, each divided by its length, are orthonormal within 1e-3.
  bool sformOrthonormal = false;
};

/// Throws InputError "PATH: FIELD: PROBLEM" for: a short or foreign header (not NIfTI-1,
/// not single-file), absurd dim, unknown datatype or bitpix not matching it, vox_offset
/// not finite or outside the file, fewer bytes (decompressed, for .nii.gz) than vox_offset
/// + voxels × bitpix / 8, pixdim of a used axis 0, negative, non-finite or out of range,
/// and a qform or sform (when its code says it is used) with non-finite or absurd values.
NiftiHeaderFacts checkNiftiFile(const std::string& path);

} // namespace tv
