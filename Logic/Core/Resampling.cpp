#include "Core/Resampling.h"

#include "Core/ItkBridge.h"
#include "Core/MemoryLimits.h"

#include <itkAffineTransform.h>
#include <itkLinearInterpolateImageFunction.h>
#include <itkNearestNeighborInterpolateImageFunction.h>
#include <itkResampleImageFilter.h>

namespace tv {

namespace {

template <typename T, typename Interpolator>
Image<T> resample(const Image<T>& input, const Geometry& grid, const RigidTransform& outputToInput, T outside,
                  ProgressReporter& progress) {
  checkAllocation("resampling output", grid.size, sizeof(T));
  using ItkImage = itk::Image<T, 3>;
  auto filter = itk::ResampleImageFilter<ItkImage, ItkImage>::New();
  filter->SetInput(viewAsItk(input.geometry, input.voxels.data()));
  filter->SetTransform(toItkAffine(outputToInput));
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
