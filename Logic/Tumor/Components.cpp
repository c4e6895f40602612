#include "Tumor/Components.h"

#include "Core/ItkBridge.h"

#include <itkConnectedComponentImageFilter.h>
#include <itkRelabelComponentImageFilter.h>

namespace tv {

std::vector<Component> connectedComponents(const ImageU8& mask) {
  using Mask = itk::Image<std::uint8_t, 3>;
  using Labels = itk::Image<std::uint32_t, 3>;
  auto components = itk::ConnectedComponentImageFilter<Mask, Labels>::New();
  components->SetInput(viewAsItk(mask.geometry, mask.voxels.data()));
  components->SetFullyConnected(true); // 26-connectivity
  auto relabel = itk::RelabelComponentImageFilter<Labels, Labels>::New(); // sorted by size
  relabel->SetInput(components->GetOutput());
  relabel->Update();
  std::vector<Component> out(relabel->GetNumberOfObjects());
  const std::uint32_t* labels = relabel->GetOutput()->GetBufferPointer();
  const auto& size = mask.geometry.size;
  std::size_t n = 0;
  for (std::size_t k = 0; k < size[2]; ++k)
    for (std::size_t j = 0; j < size[1]; ++j)
      for (std::size_t i = 0; i < size[0]; ++i, ++n)
        if (labels[n] != 0) out[labels[n] - 1].voxels.push_back({int(i), int(j), int(k)});
  return out;
}

} // namespace tv
