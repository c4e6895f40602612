#pragma once
/// Copies between tv::Image and itk::Image with full geometry. Written by hand because
/// Debian's ITK 5.2 has no ITKVtkGlue and our Image is plain data shared with the renderer.
#include "Core/Image.h"

#include <itkImage.h>
#include <itkImportImageFilter.h>

#include <algorithm>

namespace tv {

template <typename T>
typename itk::Image<T, 3>::Pointer toItk(const Image<T>& image) {
  using ItkImage = itk::Image<T, 3>;
  auto out = ItkImage::New();
  typename ItkImage::RegionType region;
  typename ItkImage::SpacingType spacing;
  typename ItkImage::PointType origin;
  typename ItkImage::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, image.geometry.size[a]);
    spacing[a] = image.geometry.spacing[a];
    origin[a] = image.geometry.origin[a];
    for (unsigned b = 0; b < 3; ++b) direction(a, b) = image.geometry.direction[b][a];
  }
  out->SetRegions(region);
  out->SetSpacing(spacing);
  out->SetOrigin(origin);
  out->SetDirection(direction);
  out->Allocate();
  std::copy(image.voxels.begin(), image.voxels.end(), out->GetBufferPointer());
  return out;
}

/// An itk::Image that borrows `voxels` (no copy): valid while `voxels` lives unchanged.
template <typename T>
typename itk::Image<T, 3>::Pointer viewAsItk(const Geometry& g, const T* voxels) {
  using Import = itk::ImportImageFilter<T, 3>;
  auto import = Import::New();
  typename Import::RegionType region;
  typename Import::SpacingType spacing;
  typename Import::OriginType origin;
  typename Import::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, g.size[a]);
    spacing[a] = g.spacing[a];
    origin[a] = g.origin[a];
    for (unsigned b = 0; b < 3; ++b) direction(a, b) = g.direction[b][a];
  }
  import->SetRegion(region);
  import->SetSpacing(spacing);
  import->SetOrigin(origin);
  import->SetDirection(direction);
  import->SetImportPointer(const_cast<T*>(voxels), g.voxelCount(), false);
  import->Update();
  typename itk::Image<T, 3>::Pointer out = import->GetOutput();
  out->DisconnectPipeline();
  return out;
}

template <typename T>
Geometry geometryOf(const itk::Image<T, 3>* image) {
  Geometry g;
  const auto size = image->GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a) {
    g.size[a] = size[a];
    g.spacing[a] = image->GetSpacing()[a];
    g.origin[a] = image->GetOrigin()[a];
    for (unsigned b = 0; b < 3; ++b) g.direction[b][a] = image->GetDirection()(a, b);
  }
  return g;
}

template <typename T>
Image<T> fromItk(const itk::Image<T, 3>* image) {
  Image<T> out;
  out.geometry = geometryOf(image);
  const T* begin = image->GetBufferPointer();
  out.voxels.assign(begin, begin + out.geometry.voxelCount());
  return out;
}

} // namespace tv
