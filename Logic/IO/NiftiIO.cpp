#include "IO/NiftiIO.h"

#include "Core/Error.h"
#include "Core/ItkBridge.h"
#include "Core/MemoryLimits.h"
#include "Core/GeometryValidation.h"
#include "Core/PendingFile.h"
#include "IO/NiftiHeaderCheck.h"

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkNiftiImageIO.h>
#include <nifti1_io.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

namespace tv {

bool isNiftiPath(const std::string& path) {
  auto endsWith = [&](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith(".nii") || endsWith(".nii.gz");
}

namespace {

/// niftilib prints its own "** ERROR" lines on stderr at its default debug level; our
/// checks say the same in one line naming the file.
void quietNiftilib() {
  static const bool once = (nifti_set_debug_level(0), true);
  (void)once;
}

/// VNL's SVD, which ITK 5.2's NIfTI reader runs on the sform, prints five lines per call on
/// std::cerr, with its source path, when it does not converge - e.g. on a subnormal entry
/// (3e-42) of a matrix our own check (NiftiHeaderCheck) found orthonormal - and ITK then uses the
/// matrix as given. ITK reports real failures as exceptions, which we turn into one line; what
/// it prints meanwhile is kept off the user's stderr. std::cerr is process-wide, so one reader
/// at a time swaps it.
class QuietItkOutput {
 public:
  QuietItkOutput() : lock_(mutex()), old_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~QuietItkOutput() { std::cerr.rdbuf(old_); }
  QuietItkOutput(const QuietItkOutput&) = delete;
  QuietItkOutput& operator=(const QuietItkOutput&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream buffer_;
  std::streambuf* old_;
};

itk::NiftiImageIO::Pointer openHeader(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a folder, not a NIfTI file");
  quietNiftilib();
  const NiftiHeaderFacts facts = checkNiftiFile(path); // before ITK sees a field: it zero-fills, aborts or spins on bad ones
  auto io = itk::NiftiImageIO::New();
  io->SetFileName(path);
  if (!io->CanReadFile(path.c_str())) throw InputError(path, "not a readable NIfTI file");
  try {
    const QuietItkOutput quiet;
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    const std::string description = e.GetDescription();
    // ITK 5.2 tests the sform's orthonormality in single precision including its
    // translation, relative to the voxel size: beyond about 3e4 mm at 1 mm voxels, or 300 mm
    // at 1e-3 mm, a valid sform fails the test and, without a qform, ITK refuses the file.
    // Our own check above found the header consistent and the sform's axes orthonormal.
    if (facts.sformUsed && facts.sformOrthonormal && description.find("orthonormal") != std::string::npos)
      throw InputError(path, "ITK 5.2 refuses this valid header: its sform translation (" + std::to_string(facts.sformTranslation.x) + ", " +
                                 std::to_string(facts.sformTranslation.y) + ", " + std::to_string(facts.sformTranslation.z) +
                                 ") mm is beyond what ITK's orthonormality test tolerates at these voxel sizes; store the origin nearer 0 or add a qform");
    throw InputError(path, "corrupt NIfTI header (ITK: " + description + ")");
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
    const QuietItkOutput quiet;
    reader->UpdateOutputInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("corrupt NIfTI header: ") + e.GetDescription());
  }
  checkGeometry(path, geometryOf<T>(reader->GetOutput()));
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("cannot read NIfTI voxels (truncated or corrupt?): ") + e.GetDescription());
  }
  return fromItk<T>(reader->GetOutput());
}

template <typename T>
void writeAs(const Geometry& geometry, const T* voxels, const std::string& path, ProgressReporter& progress) {
  if (!isNiftiPath(path)) throw InputError(path, "output must end in .nii or .nii.gz");
  PendingFile pending(path);
  {
    // Probe the folder first: niftilib reports an unwritable one with two misleading lines
    // of its own on stderr, and ITK then with "No such file or directory".
    std::ofstream probe(pending.temporaryPath(), std::ios::binary);
    if (!probe) throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
  }
  quietNiftilib();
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
  if (progress.cancelRequested()) throw Cancelled(); // Ctrl-C while compressing: no file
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
    const QuietItkOutput quiet;
    reader->UpdateOutputInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("corrupt NIfTI header: ") + e.GetDescription());
  }
  if (pixelType) *pixelType = itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType());
  const Geometry g = geometryOf<float>(reader->GetOutput());
  checkGeometry(path, g);
  return g;
}

ImageF readNiftiFloat(const std::string& path) { return readAs<float>(path); }
ImageU8 readNiftiMask(const std::string& path) { return readAs<std::uint8_t>(path); }
ImageU8 readNiftiLabels(const std::string& path, int maxLabel, const std::string& meaning) {
  // Read as float: a cast to uint8 on the way in would wrap 300 to 44 and cut 0.5 to 0.
  const ImageF stored = readAs<float>(path);
  ImageU8 labels(stored.geometry, 0);
  const auto& size = stored.geometry.size;
  for (std::size_t n = 0; n < stored.voxels.size(); ++n) {
    const float v = stored.voxels[n];
    if (!(v >= 0.0f && v <= float(maxLabel) && v == std::floor(v))) {
      char where[96];
      std::snprintf(where, sizeof where, "voxel (%zu, %zu, %zu) holds %g", n % size[0], n / size[0] % size[1], n / size[0] / size[1], double(v));
      throw InputError(path, std::string(where) + ", not a whole number in 0.." + std::to_string(maxLabel) + " (" + meaning + ")");
    }
    labels.voxels[n] = std::uint8_t(v);
  }
  return labels;
}
void writeNifti(const ImageF& image, const std::string& path, const NiftiWriteOptions& options, ProgressReporter& progress) {
  if (options.compactIntegers) {
    const bool integral = std::all_of(image.voxels.begin(), image.voxels.end(), [](float v) {
      return v >= -32768.0f && v <= 32767.0f && v == std::floor(v);
    });
    if (integral) {
      const std::vector<std::int16_t> compact(image.voxels.begin(), image.voxels.end());
      writeAs(image.geometry, compact.data(), path, progress);
      return;
    }
  }
  writeAs(image.geometry, image.voxels.data(), path, progress);
}
void writeNifti(const ImageU8& image, const std::string& path, ProgressReporter& progress) {
  writeAs(image.geometry, image.voxels.data(), path, progress);
}
void writeNifti(const ImageS16& image, const std::string& path, ProgressReporter& progress) {
  writeAs(image.geometry, image.voxels.data(), path, progress);
}
void writeNifti(const VoxelBuffer<std::int16_t>& voxels, const std::string& path, ProgressReporter& progress) {
  writeAs(voxels.geometry, voxels.data(), path, progress);
}

} // namespace tv
