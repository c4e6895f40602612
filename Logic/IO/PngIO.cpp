#include "IO/PngIO.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>

#include <cstring>
#include <filesystem>

namespace tv {

void writePng(const RgbImage& image, const std::string& path, const ProgressReporter* cancel) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  // VTK's rows run bottom-up.
  const std::size_t row = std::size_t(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(out + std::size_t(image.height - 1 - y) * row, image.rgb.data() + std::size_t(y) * row, row);
  PendingFile pending(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(pending.temporaryPath().c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0) throw InputError(path, "cannot write PNG");
  pending.commit(cancel);
}

RgbImage readPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throw InputError(path, "not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  RgbImage image{dims[0], dims[1], std::vector<std::uint8_t>(std::size_t(dims[0]) * std::size_t(dims[1]) * 3)};
  const auto* in = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x)
      for (int c = 0; c < 3; ++c)
        image.rgb[(std::size_t(y) * std::size_t(dims[0]) + std::size_t(x)) * 3 + std::size_t(c)] =
            in[(std::size_t(dims[1] - 1 - y) * std::size_t(dims[0]) + std::size_t(x)) * std::size_t(components) +
               std::size_t(std::min(c, components - 1))];
  return image;
}

} // namespace tv
