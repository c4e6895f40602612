#include "Tumor/Components.h"

#include "Core/ItkBridge.h"

#include <itkConnectedComponentImageFilter.h>
#include <itkRelabelComponentImageFilter.h>

#include <algorithm>
#include <climits>
#include <cstdint>

namespace tv {

std::vector<Component> connectedComponents(const ImageU8& mask) {
  // Labelling runs on the bounding box of the set voxels only: a tumor mask fills a few
  // percent of a head volume, and ITK's filter costs per voxel of its input (profiled on the
  // sample index: 14 regions x 7.1 M voxels were 90 % of `tumorvis ellipsoids`).
  const VoxelBox box = boundingBox(mask, 0);
  if (box.empty()) return {};
  const ImageU8 part = crop(mask, box);
  using Mask = itk::Image<std::uint8_t, 3>;
  using Labels = itk::Image<std::uint32_t, 3>;
  auto components = itk::ConnectedComponentImageFilter<Mask, Labels>::New();
  components->SetInput(viewAsItk(part.geometry, part.voxels.data()));
  components->SetFullyConnected(true); // 26-connectivity
  auto relabel = itk::RelabelComponentImageFilter<Labels, Labels>::New(); // sorted by size
  relabel->SetInput(components->GetOutput());
  relabel->Update();
  std::vector<Component> out(relabel->GetNumberOfObjects());
  const std::uint32_t* labels = relabel->GetOutput()->GetBufferPointer();
  const auto& size = part.geometry.size;
  std::size_t n = 0;
  for (std::size_t k = 0; k < size[2]; ++k)
    for (std::size_t j = 0; j < size[1]; ++j)
      for (std::size_t i = 0; i < size[0]; ++i, ++n)
        if (labels[n] != 0)
          out[labels[n] - 1].voxels.push_back({int(i) + box.lo[0], int(j) + box.lo[1], int(k) + box.lo[2]});
  return out;
}

ImageU8 crop(const ImageU8& image, const VoxelBox& box) {
  Geometry g = image.geometry;
  for (std::size_t a = 0; a < 3; ++a) g.size[a] = std::size_t(box.hi[a] - box.lo[a] + 1);
  g.origin = image.geometry.indexToWorld(glm::dvec3(box.lo[0], box.lo[1], box.lo[2]));
  ImageU8 out(g, 0);
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i)
        out.at(i, j, k) = image.at(i + std::size_t(box.lo[0]), j + std::size_t(box.lo[1]), k + std::size_t(box.lo[2]));
  return out;
}

void paste(ImageU8& image, const ImageU8& part, const VoxelBox& box) {
  const auto& s = part.geometry.size;
  for (std::size_t k = 0; k < s[2]; ++k)
    for (std::size_t j = 0; j < s[1]; ++j)
      for (std::size_t i = 0; i < s[0]; ++i)
        image.at(i + std::size_t(box.lo[0]), j + std::size_t(box.lo[1]), k + std::size_t(box.lo[2])) = part.at(i, j, k);
}

} // namespace tv
