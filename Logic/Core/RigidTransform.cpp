#include "Core/RigidTransform.h"

#include "Core/Error.h"
#include "Core/ItkMatrix.h"
#include "Core/PendingFile.h"

#include <itkAffineTransform.h>
#include <itkHDF5TransformIOFactory.h>
#include <itkTransformFactoryBase.h>
#include <itkTransformFileReader.h>
#include <itkTransformFileWriter.h>
#include <itkTxtTransformIOFactory.h>

#include <cmath>
#include <mutex>

namespace tv {

RigidTransform RigidTransform::inverse() const {
  RigidTransform inv;
  inv.rotation = glm::inverse(rotation);
  inv.translation = -(inv.rotation * translation);
  return inv;
}

RigidTransform RigidTransform::then(const RigidTransform& next) const {
  RigidTransform out;
  out.rotation = next.rotation * rotation;
  out.translation = next.rotation * translation + next.translation;
  return out;
}

RigidTransform RigidTransform::fromEuler(const glm::dvec3& a, const glm::dvec3& center,
                                         const glm::dvec3& t) {
  const double cx = std::cos(a.x), sx = std::sin(a.x);
  const double cy = std::cos(a.y), sy = std::sin(a.y);
  const double cz = std::cos(a.z), sz = std::sin(a.z);
  // glm is column-major: glm::dmat3(col0, col1, col2).
  const glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, cx, sx), glm::dvec3(0, -sx, cx));
  const glm::dmat3 ry(glm::dvec3(cy, 0, -sy), glm::dvec3(0, 1, 0), glm::dvec3(sy, 0, cy));
  const glm::dmat3 rz(glm::dvec3(cz, sz, 0), glm::dvec3(-sz, cz, 0), glm::dvec3(0, 0, 1));
  RigidTransform out;
  out.rotation = rz * rx * ry;
  // ITK: T(p) = R (p - c) + c + t
  out.translation = center + t - out.rotation * center;
  return out;
}

namespace {
void registerTransformIO() {
  static std::once_flag once;
  std::call_once(once, [] {
    itk::TransformFactoryBase::RegisterDefaultTransforms();
    itk::TxtTransformIOFactory::RegisterOneFactory();
    itk::HDF5TransformIOFactory::RegisterOneFactory();
  });
}
} // namespace

void writeItkTransform(const RigidTransform& transform, const std::string& path) {
  registerTransformIO();
  const auto affine = toItkAffine(transform);
  PendingFile pending(path); // a failed write leaves an older transform intact
  auto writer = itk::TransformFileWriterTemplate<double>::New();
  writer->SetInput(affine);
  writer->SetFileName(pending.temporaryPath());
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("cannot write transform: ") + e.GetDescription());
  }
  pending.commit();
}

RigidTransform readItkTransform(const std::string& path) {
  registerTransformIO();
  auto reader = itk::TransformFileReaderTemplate<double>::New();
  reader->SetFileName(path);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("not a readable ITK transform file: ") + e.GetDescription());
  }
  const auto* list = reader->GetTransformList();
  if (list->empty()) throw InputError(path, "transform file holds no transform");
  using Base = itk::MatrixOffsetTransformBase<double, 3, 3>;
  const auto* base = dynamic_cast<const Base*>(list->front().GetPointer());
  if (!base) throw InputError(path, std::string("transform is not linear: ") + list->front()->GetNameOfClass());
  return rigidTransformOf(*base);
}

} // namespace tv
