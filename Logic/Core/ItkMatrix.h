#pragma once
/// glm <-> ITK for 3x3 matrices and rigid transforms, the one place that knows both layouts:
/// glm indexes [column][row], ITK (row, column). Written by hand: neither library knows the other.
#include "Core/RigidTransform.h"

#include <itkAffineTransform.h>
#include <itkMatrix.h>
#include <itkMatrixOffsetTransformBase.h>

namespace tv {

inline itk::Matrix<double, 3, 3> toItkMatrix(const glm::dmat3& m) {
  itk::Matrix<double, 3, 3> out;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) out(r, c) = m[int(c)][int(r)];
  return out;
}

inline glm::dmat3 toGlmMatrix(const itk::Matrix<double, 3, 3>& m) {
  glm::dmat3 out;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) out[int(c)][int(r)] = m(r, c);
  return out;
}

/// p' = rotation * p + translation as ITK's affine transform (matrix and offset, no centre).
inline itk::AffineTransform<double, 3>::Pointer toItkAffine(const RigidTransform& t) {
  auto affine = itk::AffineTransform<double, 3>::New();
  itk::AffineTransform<double, 3>::OutputVectorType offset;
  for (unsigned r = 0; r < 3; ++r) offset[r] = t.translation[int(r)];
  affine->SetMatrix(toItkMatrix(t.rotation));
  affine->SetOffset(offset);
  return affine;
}

/// Any linear ITK transform (rigid, versor, Euler, affine) as matrix and offset.
inline RigidTransform rigidTransformOf(const itk::MatrixOffsetTransformBase<double, 3, 3>& t) {
  RigidTransform out;
  out.rotation = toGlmMatrix(t.GetMatrix());
  for (unsigned r = 0; r < 3; ++r) out.translation[int(r)] = t.GetOffset()[r];
  return out;
}

} // namespace tv
