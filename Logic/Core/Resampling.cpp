#include "Core/Resampling.h"

#include "Core/ItkBridge.h"
#include "Core/MemoryLimits.h"

#include <itkAffineTransform.h>
#include <itkLinearInterpolateImageFunction.h>
#include <itkNearestNeighborInterpolateImageFunction.h>
#include <itkResampleImageFilter.h>

namespace tv {

namespace {

itk::AffineTransform<double, 3>::Pointer toItkTransform(const RigidTransform& t) {
  auto affine = itk::AffineTransform<double, 3>::New();
  itk::AffineTransform<double, 3>::MatrixType m;
  itk::AffineTransform<double, 3>::OutputVectorType offset;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = t.rotation[c][r];
    offset[r] = t.translation[r];
  }
  affine->SetMatrix(m);
  affine->SetOffset(offset);
  return affine;
}

template <typename T, typename Interpolator>
Image<T> resample(const Image<T>& input, const Geometry& grid, const RigidTransform& outputToInput, T outside,
                  ProgressReporter& progress) {
  checkAllocation("resampling output", grid.size, sizeof(T));
  using ItkImage = itk::Image<T, 3>;
  auto filter = itk::ResampleImageFilter<ItkImage, ItkImage>::New();
  filter->SetInput(viewAsItk(input.geometry, input.voxels.data()));
  filter->SetTransform(toItkTransform(outputToInput));
  filter->SetInterpolator(Interpolator::New());
  filter->SetDefaultPixelValue(outside);
  const ItkGeometry g = toItkGeometry(grid);
  filter->SetSize(g.size);
  filter->SetOutputSpacing(g.spacing);
  filter->SetOutputOrigin(g.origin);
  filter->SetOutputDirection(g.direction);
  updateCancellable(filter, progress, "resampling");
  return fromItk<T>(filter->GetOutput());
}

} // namespace

ImageF resampleLinear(const ImageF& input, const Geometry& grid, const RigidTransform& outputToInput, float outside,
                      ProgressReporter& progress) {
  return resample<float, itk::LinearInterpolateImageFunction<itk::Image<float, 3>, double>>(input, grid, outputToInput,
                                                                                           outside, progress);
}

ImageU8 resampleNearest(const ImageU8& input, const Geometry& grid, const RigidTransform& outputToInput,
                        ProgressReporter& progress) {
  return resample<std::uint8_t, itk::NearestNeighborInterpolateImageFunction<itk::Image<std::uint8_t, 3>, double>>(
      input, grid, outputToInput, 0, progress);
}

} // namespace tv
