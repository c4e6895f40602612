#include "IO/PngIO.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkPNGImageIO.h>
#include <itkRGBPixel.h>

#include <cstring>
#include <filesystem>

namespace tv {

namespace {
using RgbItkImage = itk::Image<itk::RGBPixel<std::uint8_t>, 2>;
static_assert(sizeof(itk::RGBPixel<std::uint8_t>) == 3, "RgbImage rows are copied as bytes");
} // namespace

void writePng(const RgbImage& image, const std::string& path, const ProgressReporter* cancel) {
  auto data = RgbItkImage::New();
  RgbItkImage::SizeType size;
  size[0] = itk::SizeValueType(image.width);
  size[1] = itk::SizeValueType(image.height);
  data->SetRegions(RgbItkImage::RegionType(size));
  data->Allocate();
  // ITK's first row is the PNG's top row, as in RgbImage.
  std::memcpy(data->GetBufferPointer(), image.rgb.data(), std::size_t(image.width) * std::size_t(image.height) * 3);
  PendingFile pending(path);
  auto writer = itk::ImageFileWriter<RgbItkImage>::New();
  writer->SetImageIO(itk::PNGImageIO::New()); // by type, whatever the temporary file's name
  writer->SetInput(data);
  writer->SetFileName(pending.temporaryPath());
  try {
    writer->Update();
  } catch (const itk::ExceptionObject&) {
    throw InputError(path, "cannot write PNG");
  }
  pending.commit(cancel);
}

RgbImage readPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
  auto io = itk::PNGImageIO::New();
  if (!io->CanReadFile(path.c_str())) throw InputError(path, "not a PNG file");
  // ITK converts grey, grey + alpha and RGBA files to RGB on the way in.
  auto reader = itk::ImageFileReader<RgbItkImage>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("cannot read PNG: ") + e.GetDescription());
  }
  const RgbItkImage* data = reader->GetOutput();
  const auto size = data->GetLargestPossibleRegion().GetSize();
  RgbImage image{int(size[0]), int(size[1]), std::vector<std::uint8_t>(std::size_t(size[0]) * std::size_t(size[1]) * 3)};
  std::memcpy(image.rgb.data(), data->GetBufferPointer(), image.rgb.size());
  return image;
}

} // namespace tv
