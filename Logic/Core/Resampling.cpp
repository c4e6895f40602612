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
Image<T> resample(const Image<T>& input, const Geometry& grid, const RigidTransform& outputToInput, T outside) {
  checkAllocation("resampling output", grid.size, sizeof(T));
  using ItkImage = itk::Image<T, 3>;
  auto filter = itk::ResampleImageFilter<ItkImage, ItkImage>::New();
  filter->SetInput(toItk(input));
  filter->SetTransform(toItkTransform(outputToInput));
  filter->SetInterpolator(Interpolator::New());
  filter->SetDefaultPixelValue(outside);
  typename ItkImage::SizeType size;
  typename ItkImage::SpacingType spacing;
  typename ItkImage::PointType origin;
  typename ItkImage::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = grid.size[a];
    spacing[a] = grid.spacing[a];
    origin[a] = grid.origin[a];
    for (unsigned b = 0; b < 3; ++b) direction(a, b) = grid.direction[b][a];
  }
  filter->SetSize(size);
  filter->SetOutputSpacing(spacing);
  filter->SetOutputOrigin(origin);
  filter->SetOutputDirection(direction);
  filter->Update();
  return fromItk<T>(filter->GetOutput());
}

} // namespace

ImageF resampleLinear(const ImageF& input, const Geometry& grid, const RigidTransform& outputToInput, float outside) {
  return resample<float, itk::LinearInterpolateImageFunction<itk::Image<float, 3>, double>>(input, grid, outputToInput,
                                                                                           outside);
}

ImageU8 resampleNearest(const ImageU8& input, const Geometry& grid, const RigidTransform& outputToInput) {
  return resample<std::uint8_t, itk::NearestNeighborInterpolateImageFunction<itk::Image<std::uint8_t, 3>, double>>(
      input, grid, outputToInput, 0);
}

} // namespace tv
