#include "IO/NiftiIO.h"

#include "Core/Error.h"
#include "Core/ItkBridge.h"
#include "Core/MemoryLimits.h"
#include "Core/PendingFile.h"

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkNiftiImageIO.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tv {

bool isNiftiPath(const std::string& path) {
  auto endsWith = [&](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith(".nii") || endsWith(".nii.gz");
}

namespace {

itk::NiftiImageIO::Pointer openHeader(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
  auto io = itk::NiftiImageIO::New();
  io->SetFileName(path);
  if (!io->CanReadFile(path.c_str())) throw InputError(path, "not a readable NIfTI file");
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("corrupt NIfTI header: ") + e.GetDescription());
  }
  if (io->GetNumberOfDimensions() < 3 && io->GetNumberOfDimensions() != 2)
    throw InputError(path, "NIfTI image has " + std::to_string(io->GetNumberOfDimensions()) + " dimensions, 3 expected");
  if (io->GetNumberOfDimensions() > 3) {
    for (unsigned d = 3; d < io->GetNumberOfDimensions(); ++d)
      if (io->GetDimensions(d) > 1) throw InputError(path, "4D NIfTI (time series) is not supported");
  }
  if (io->GetNumberOfComponents() != 1)
    throw InputError(path, "NIfTI image has " + std::to_string(io->GetNumberOfComponents()) + " components per voxel, 1 expected");
  return io;
}

template <typename T>
Image<T> readAs(const std::string& path) {
  auto io = openHeader(path);
  std::array<std::size_t, 3> size{1, 1, 1};
  for (unsigned d = 0; d < std::min(3u, io->GetNumberOfDimensions()); ++d) size[d] = io->GetDimensions(d);
  checkAllocation(path, size, sizeof(T) + io->GetComponentSize());
  using ItkImage = itk::Image<T, 3>;
  auto reader = itk::ImageFileReader<ItkImage>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("cannot read NIfTI voxels (truncated or corrupt?): ") + e.GetDescription());
  }
  return fromItk<T>(reader->GetOutput());
}

template <typename T>
void writeAs(const Geometry& geometry, const T* voxels, const std::string& path) {
  if (!isNiftiPath(path)) throw InputError(path, "output must end in .nii or .nii.gz");
  PendingFile pending(path);
  auto writer = itk::ImageFileWriter<itk::Image<T, 3>>::New();
  writer->SetImageIO(itk::NiftiImageIO::New());
  writer->SetInput(viewAsItk(geometry, voxels));
  writer->SetFileName(pending.temporaryPath());
  writer->SetUseCompression(path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("cannot write NIfTI: ") + e.GetDescription());
  }
  pending.commit();
}

} // namespace

Geometry readNiftiGeometry(const std::string& path, std::string* pixelType) {
  auto io = openHeader(path);
  // Read through ITK's reader so geometry handling (qform/sform, RAS->LPS) is ITK's own.
  auto reader = itk::ImageFileReader<itk::Image<float, 3>>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path);
  try {
    reader->UpdateOutputInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("corrupt NIfTI header: ") + e.GetDescription());
  }
  if (pixelType) *pixelType = itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType());
  return geometryOf<float>(reader->GetOutput());
}

ImageF readNiftiFloat(const std::string& path) { return readAs<float>(path); }
ImageU8 readNiftiMask(const std::string& path) { return readAs<std::uint8_t>(path); }
void writeNifti(const ImageF& image, const std::string& path, const NiftiWriteOptions& options) {
  if (options.compactIntegers) {
    const bool integral = std::all_of(image.voxels.begin(), image.voxels.end(), [](float v) {
      return v >= -32768.0f && v <= 32767.0f && v == std::floor(v);
    });
    if (integral) {
      const std::vector<std::int16_t> compact(image.voxels.begin(), image.voxels.end());
      writeAs(image.geometry, compact.data(), path);
      return;
    }
  }
  writeAs(image.geometry, image.voxels.data(), path);
}
void writeNifti(const ImageU8& image, const std::string& path) { writeAs(image.geometry, image.voxels.data(), path); }

} // namespace tv
