#pragma once
/// Between tv::Image and itk::Image with full geometry (borrowed views, copies back). Written by hand because
/// Debian's ITK 5.2 has no ITKVtkGlue and our Image is plain data shared with the renderer.
#include "Core/Image.h"
#include "Core/ItkMatrix.h"
#include "Core/Progress.h"

#include <itkImage.h>
#include <itkImportImageFilter.h>
#include <itkProcessObject.h>

#include <algorithm>

namespace tv {

/// Geometry in ITK's types (ITK's direction(row, column) = component row of axis column).
struct ItkGeometry {
  itk::Size<3> size;
  itk::Vector<double, 3> spacing;
  itk::Point<double, 3> origin;
  itk::Matrix<double, 3, 3> direction;
};

inline ItkGeometry toItkGeometry(const Geometry& g) {
  ItkGeometry out;
  for (unsigned a = 0; a < 3; ++a) {
    out.size[a] = g.size[a];
    out.spacing[a] = g.spacing[a];
    out.origin[a] = g.origin[a];
  }
  out.direction = toItkMatrix(g.direction);
  return out;
}

/// An itk::Image that borrows `voxels` (no copy): valid while `voxels` lives unchanged.
template <typename T>
typename itk::Image<T, 3>::Pointer viewAsItk(const Geometry& geometry, const T* voxels) {
  const ItkGeometry g = toItkGeometry(geometry);
  auto import = itk::ImportImageFilter<T, 3>::New();
  import->SetRegion(typename itk::ImportImageFilter<T, 3>::RegionType(g.size));
  import->SetSpacing(g.spacing);
  import->SetOrigin(g.origin);
  import->SetDirection(g.direction);
  import->SetImportPointer(const_cast<T*>(voxels), geometry.voxelCount(), false);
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
  }
  g.direction = toGlmMatrix(image->GetDirection());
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

/// Runs an ITK filter's Update() so that `progress` sees its progress and can stop it:
/// ITK polls AbortGenerateData between chunks, set here once cancel is requested; ITK's
/// ProcessAborted becomes tv::Cancelled.
inline void updateCancellable(itk::ProcessObject* filter, ProgressReporter& progress, const std::string& stage) {
  const unsigned long tag = filter->AddObserver(itk::ProgressEvent(), [filter, &progress, &stage](const itk::EventObject&) {
    if (progress.cancelRequested()) filter->AbortGenerateDataOn();
    else progress.report(filter->GetProgress(), stage);
  });
  try {
    filter->Update();
  } catch (const itk::ProcessAborted&) {
    filter->RemoveObserver(tag);
    throw Cancelled();
  }
  filter->RemoveObserver(tag);
  if (progress.cancelRequested()) throw Cancelled();
}

} // namespace tv
