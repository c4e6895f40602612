#include "IO/DicomVolumeReader.h"

#include "Core/Error.h"
#include "Core/MemoryLimits.h"
#include "IO/DicomCodecs.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <type_traits>

namespace tv {

namespace {

/// Stored bits -> rescaled value -> `out`; false (at the first voxel) when Out is int16 and the
/// value as float is not a whole number in int16's range, the test writeNifti's compact
/// storage applies, so both paths store the same voxels.
template <typename Raw, typename Out>
bool convertFrame(const Raw* raw, std::size_t count, const DicomSeries& s, const DicomSlice& slice, Out* out) {
  const int bits = s.bitsStored > 0 && s.bitsStored <= int(sizeof(Raw) * 8) ? s.bitsStored : int(sizeof(Raw) * 8);
  using Wide = std::uint64_t;
  const Wide mask = bits >= 64 ? ~Wide(0) : ((Wide(1) << bits) - 1);
  const Wide signBit = Wide(1) << (bits - 1);
  const bool isSigned = s.pixelRepresentation == 1;
  if constexpr (std::is_same_v<Out, std::int16_t> && sizeof(Raw) <= 2) {
    // Slope 1 and a whole intercept (most MR and CT): the value is the stored integer plus the
    // intercept, exact in double and float (|value| < 2^24), so integer arithmetic gives the
    // same voxels and the same range test as the loop below, without per-voxel floating point
    // (perf record of `convert`: that loop was half of the pixel reading).
    if (slice.rescaleSlope == 1.0 && slice.rescaleIntercept == std::floor(slice.rescaleIntercept) &&
        std::abs(slice.rescaleIntercept) <= 65536.0) {
      const std::int32_t intercept = std::int32_t(slice.rescaleIntercept);
      const std::uint32_t m = std::uint32_t(mask), sign = std::uint32_t(signBit);
      std::int32_t low = 0, high = 0; // of the values before the intercept
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t b = std::uint32_t(raw[i]) & m;
        const std::int32_t v = isSigned && (b & sign) ? std::int32_t(b) - std::int32_t(m) - 1 : std::int32_t(b);
        low = std::min(low, v);
        high = std::max(high, v);
        out[i] = Out(v + intercept); // wraps only when out of range: then refused below
      }
      return low + intercept >= -32768 && high + intercept <= 32767;
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Wide bitsValue = Wide(raw[i]) & mask;
    double value;
    if (isSigned && (bitsValue & signBit)) value = double(std::int64_t(bitsValue) - std::int64_t(mask) - 1);
    else value = double(bitsValue);
    const float rescaled = float(value * slice.rescaleSlope + slice.rescaleIntercept);
    if constexpr (std::is_same_v<Out, float>) {
      out[i] = rescaled;
    } else {
      if (!(rescaled >= -32768.0f && rescaled <= 32767.0f && rescaled == std::floor(rescaled))) return false;
      out[i] = Out(rescaled);
    }
  }
  return true;
}

/// Decodes the listed frames of one file into their slice planes of `volume`; false when a
/// value does not fit T (see convertFrame).
template <typename T>
bool readFile(const std::string& path, const std::vector<std::pair<std::size_t, const DicomSlice*>>& planes,
              const DicomSeries& s, T* voxels) {
  DcmFileFormat file;
  OFCondition status = file.loadFile(path.c_str());
  if (status.bad()) throw InputError(path, std::string("truncated or corrupt DICOM file (") + status.text() + ")");
  DcmDataset* ds = file.getDataset();
  const E_TransferSyntax xfer = ds->getOriginalXfer();
  if (DcmXfer(xfer).isEncapsulated()) {
    status = ds->chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
    if (status.bad() || !ds->canWriteXfer(EXS_LittleEndianExplicit))
      throw InputError(path, std::string("codec unavailable for transfer syntax ") + DcmXfer(xfer).getXferName() +
                                 " (" + DcmXfer(xfer).getXferID() + ")");
  }
  DcmElement* pixels = nullptr;
  if (ds->findAndGetElement(DCM_PixelData, pixels).bad() || !pixels)
    throw InputError(path, "no PixelData (7FE0,0010) element: file truncated or not an image");
  const std::size_t framePixels = std::size_t(s.rows) * std::size_t(s.columns);
  const std::size_t bytesPerPixel = std::size_t(s.bitsAllocated / 8);
  const std::size_t available = pixels->getLength();
  std::size_t lastFrame = 0;
  for (const auto& plane : planes) lastFrame = std::max(lastFrame, std::size_t(plane.second->frame));
  const std::size_t needed = (lastFrame + 1) * framePixels * bytesPerPixel;
  if (available < needed)
    throw InputError(path, "pixel data truncated: " + std::to_string(available) + " bytes, " +
                               std::to_string(needed) + " expected");
  for (const auto& [planeIndex, slice] : planes) {
    T* out = voxels + planeIndex * framePixels;
    const std::size_t offset = std::size_t(slice->frame) * framePixels;
    bool ok = false, fits = true;
    if (s.bitsAllocated == 8) {
      Uint8* raw = nullptr;
      ok = pixels->getUint8Array(raw).good() && raw;
      if (ok) fits = convertFrame(raw + offset, framePixels, s, *slice, out);
    } else if (s.bitsAllocated == 16) {
      Uint16* raw = nullptr;
      ok = pixels->getUint16Array(raw).good() && raw;
      if (ok) fits = convertFrame(raw + offset, framePixels, s, *slice, out);
    } else {
      Uint32* raw = nullptr;
      ok = pixels->getUint32Array(raw).good() && raw;
      if (!ok) { // 32-bit pixel data is often stored as OW; reinterpret the bytes.
        Uint16* words = nullptr;
        ok = pixels->getUint16Array(words).good() && words;
        raw = reinterpret_cast<Uint32*>(words);
      }
      if (ok) fits = convertFrame(raw + offset, framePixels, s, *slice, out);
    }
    if (!ok) throw InputError(path, "cannot access pixel data as " + std::to_string(s.bitsAllocated) + "-bit values");
    if (!fits) return false;
  }
  return true;
}

/// Before allocating: an empty series or one beyond the caps and the memory is an InputError.
void checkReadable(const DicomSeries& series, std::size_t bytesPerVoxel) {
  // The series' folder; a bare file name ("IM0001.dcm", read in the current folder) names itself.
  const std::string folder = series.slices.empty() ? "" : std::filesystem::path(series.slices.front().path).parent_path().string();
  const std::string subject = series.slices.empty() ? series.uid : folder.empty() ? series.slices.front().path : folder;
  if (series.slices.empty()) throw InputError(subject, "series has no slices");
  checkAllocation(subject, series.geometry.size, bytesPerVoxel);
}

/// All readers, into series.geometry.voxelCount() values at `voxels` (checkReadable first):
/// false when a value does not fit T.
template <typename T>
bool readVolume(const DicomSeries& series, ProgressReporter& progress, T* voxels) {
  registerDicomCodecs();

  // One task per file, so a multi-frame file is decoded once.
  std::map<std::string, std::vector<std::pair<std::size_t, const DicomSlice*>>> byFile;
  for (std::size_t k = 0; k < series.slices.size(); ++k) byFile[series.slices[k].path].push_back({k, &series.slices[k]});
  std::vector<const decltype(byFile)::value_type*> tasks;
  for (const auto& entry : byFile) tasks.push_back(&entry);

  std::atomic<bool> fits{true};
  tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t t) {
    if (progress.cancelRequested() || !fits) return;
    if (!readFile(tasks[t]->first, tasks[t]->second, series, voxels)) fits = false;
  });
  progress.step(1.0, "reading DICOM pixels");
  return fits;
}

} // namespace

ImageF readDicomVolume(const DicomSeries& series, ProgressReporter& progress) {
  checkReadable(series, sizeof(float));
  ImageF volume(series.geometry);
  readVolume(series, progress, volume.voxels.data());
  return volume;
}

std::optional<ImageS16> readDicomVolumeInt16(const DicomSeries& series, ProgressReporter& progress) {
  // 32-bit stored values rarely fit: read those as float at once instead of twice.
  if (series.bitsAllocated > 16) return std::nullopt;
  checkReadable(series, sizeof(std::int16_t));
  ImageS16 volume(series.geometry);
  if (!readVolume(series, progress, volume.voxels.data())) return std::nullopt;
  return volume;
}

std::optional<VoxelBuffer<std::int16_t>> readDicomVoxelsInt16(const DicomSeries& series, ProgressReporter& progress) {
  if (series.bitsAllocated > 16) return std::nullopt;
  checkReadable(series, sizeof(std::int16_t));
  VoxelBuffer<std::int16_t> volume(series.geometry);
  if (!readVolume(series, progress, volume.data())) return std::nullopt;
  return volume;
}

} // namespace tv
