#include "IO/NiftiHeaderCheck.h"

#include "Core/Error.h"
#include "Core/GeometryValidation.h"
#include "Core/MemoryLimits.h"
#include "Core/NumberText.h"

#include <nifti1.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace tv {

namespace {

bool isGzip(const std::string& path) { return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0; }

/// Reads the data bytes of `path` (decompressed for .gz) from the start, stopping once `limit`
/// bytes are seen; returns how many there are (up to `limit`) and fills `head` with the first
/// head.size() of them.
std::uintmax_t countBytes(const std::string& path, std::uintmax_t limit, std::vector<char>& head) {
  if (!isGzip(path)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open (" + std::string(std::strerror(errno)) + ")");
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path, "cannot read (" + ec.message() + ")");
    return std::min(size, limit);
  }
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path, "cannot open (" + std::string(std::strerror(errno)) + ")");
  std::vector<char> buffer(1 << 20);
  std::uintmax_t total = 0;
  // A stream cut short still yields its first bytes, then an error: what counts is whether
  // enough bytes came.
  while (total < limit) {
    const int n = gzread(file, buffer.data(), unsigned(buffer.size()));
    if (n <= 0) break;
    if (total < head.size()) std::memcpy(head.data() + total, buffer.data(), std::min<std::size_t>(std::size_t(n), head.size() - std::size_t(total)));
    total += std::uintmax_t(n);
  }
  gzclose(file);
  if (total < head.size()) head.resize(std::size_t(total));
  return std::min(total, limit);
}

template <typename T>
void swapBytes(T& value) {
  char* b = reinterpret_cast<char*>(&value);
  std::reverse(b, b + sizeof(T));
}

void swapHeader(nifti_1_header& h) {
  swapBytes(h.sizeof_hdr);
  for (auto& d : h.dim) swapBytes(d);
  swapBytes(h.datatype);
  swapBytes(h.bitpix);
  for (auto& p : h.pixdim) swapBytes(p);
  swapBytes(h.vox_offset);
  swapBytes(h.qform_code);
  swapBytes(h.sform_code);
  for (float* f : {&h.quatern_b, &h.quatern_c, &h.quatern_d, &h.qoffset_x, &h.qoffset_y, &h.qoffset_z}) swapBytes(*f);
  for (float* row : {h.srow_x, h.srow_y, h.srow_z})
    for (int c = 0; c < 4; ++c) swapBytes(row[c]);
}

/// Bits per voxel of a NIfTI-1 datatype, 0 if unknown.
int bitsOf(int datatype) {
  switch (datatype) {
  case DT_UINT8: case DT_INT8: return 8;
  case DT_INT16: case DT_UINT16: return 16;
  case DT_INT32: case DT_UINT32: case DT_FLOAT32: return 32;
  case DT_RGB24: return 24;
  case DT_INT64: case DT_UINT64: case DT_FLOAT64: case DT_COMPLEX64: case DT_RGBA32: return datatype == DT_RGBA32 ? 32 : 64;
  case DT_COMPLEX128: case DT_FLOAT128: return 128;
  case DT_COMPLEX256: return 256;
  default: return 0;
  }
}

} // namespace

NiftiHeaderFacts checkNiftiFile(const std::string& path) {
  NiftiHeaderFacts facts;
  std::vector<char> head(sizeof(nifti_1_header));
  // First the header alone, to learn how many bytes the voxels need.
  countBytes(path, sizeof(nifti_1_header), head);
  if (head.size() < sizeof(nifti_1_header))
    throw InputError(path, "truncated NIfTI header (" + std::to_string(head.size()) + " of 348 bytes)");
  nifti_1_header h;
  std::memcpy(&h, head.data(), sizeof h);
  if (h.sizeof_hdr != 348) {
    nifti_1_header swapped = h;
    swapHeader(swapped);
    if (swapped.sizeof_hdr == 348) h = swapped;
    else if (h.sizeof_hdr == 540 || swapped.sizeof_hdr == 540) throw InputError(path, "NIfTI-2 header: not supported (NIfTI-1 only)");
    else throw InputError(path, "sizeof_hdr: " + std::to_string(h.sizeof_hdr) + ", not a NIfTI-1 header (348)");
  }
  if (std::memcmp(h.magic, "n+1", 4) != 0) {
    if (std::memcmp(h.magic, "ni1", 4) == 0) throw InputError(path, "magic: 'ni1' is a .hdr/.img pair, not a single-file .nii");
    throw InputError(path, "magic: not 'n+1' (not a NIfTI-1 file)");
  }
  if (h.dim[0] < 1 || h.dim[0] > 7) throw InputError(path, "dim[0]: " + std::to_string(h.dim[0]) + " dimensions, 1..7 expected");
  std::uintmax_t voxels = 1;
  for (int d = 1; d <= h.dim[0]; ++d) {
    if (h.dim[d] < 1) throw InputError(path, "dim[" + std::to_string(d) + "]: " + std::to_string(h.dim[d]) + ", at least 1 expected");
    voxels *= std::uintmax_t(h.dim[d]); // each at most 32767: below 2^105 only with the cap below
    if (voxels > kMaxVoxels) break;      // reported by checkAllocation with the dimensions
  }
  std::array<std::size_t, 3> size{1, 1, 1};
  for (int d = 1; d <= std::min<int>(3, h.dim[0]); ++d) size[std::size_t(d - 1)] = std::size_t(h.dim[d]);
  checkAllocation(path, size, 1); // the caps on dimensions and voxels; memory is checked by the reader
  if (voxels > kMaxVoxels) throw InputError(path, "dim: absurd image dimensions (more than " + std::to_string(kMaxVoxels) + " voxels)");
  const int bits = bitsOf(h.datatype);
  if (bits == 0) throw InputError(path, "datatype: " + std::to_string(h.datatype) + " is not a NIfTI-1 datatype");
  if (h.bitpix != bits)
    throw InputError(path, "bitpix: " + std::to_string(h.bitpix) + " does not match datatype " + std::to_string(h.datatype) + " (" +
                               std::to_string(bits) + " bits)");
  // The upper bound keeps the byte count below an integer's range (tv_fuzz_nifti: 1.1e27 made
  // the conversion undefined); no file holds 9e15 bytes of header.
  if (!std::isfinite(h.vox_offset) || h.vox_offset < 352 || h.vox_offset > 9e15 || h.vox_offset != std::floor(h.vox_offset))
    throw InputError(path, "vox_offset: " + shortNumber(h.vox_offset) + ", a whole number from 352 to 9e15 expected");
  for (int a = 1; a <= std::min<int>(3, h.dim[0]); ++a) checkSpacing(path, "pixdim[" + std::to_string(a) + "]", h.pixdim[a]);
  if (h.qform_code > 0) {
    const double b = h.quatern_b, c = h.quatern_c, d = h.quatern_d;
    if (!std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d) || b * b + c * c + d * d > 1.0 + kDirectionTolerance)
      throw InputError(path, "qform: quatern_b, c, d (" + shortNumber(b) + ", " + shortNumber(c) + ", " + shortNumber(d) + ") are not a rotation");
    checkPosition(path, "qform: qoffset", glm::dvec3(h.qoffset_x, h.qoffset_y, h.qoffset_z));
  }
  if (h.sform_code > 0) {
    const float* rows[3] = {h.srow_x, h.srow_y, h.srow_z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(rows[r][c]))
          throw InputError(path, std::string("sform: srow_") + "xyz"[r] + "[" + std::to_string(c) + "] is " + shortNumber(rows[r][c]));
    for (int c = 0; c < 3; ++c)
      checkSpacing(path, "sform: length of column " + std::to_string(c) + " of srow",
                   std::sqrt(double(rows[0][c]) * rows[0][c] + double(rows[1][c]) * rows[1][c] + double(rows[2][c]) * rows[2][c]));
    facts.sformUsed = true;
    facts.sformTranslation = glm::dvec3(h.srow_x[3], h.srow_y[3], h.srow_z[3]);
    glm::dvec3 axes[3];
    for (int c = 0; c < 3; ++c) axes[c] = glm::normalize(glm::dvec3(rows[0][c], rows[1][c], rows[2][c]));
    facts.sformOrthonormal = std::abs(glm::dot(axes[0], axes[1])) < 1e-3 && std::abs(glm::dot(axes[0], axes[2])) < 1e-3 &&
                             std::abs(glm::dot(axes[1], axes[2])) < 1e-3;
    checkPosition(path, "sform: translation (srow_x/y/z[3])", facts.sformTranslation);
  }
  // Then the voxels: every declared byte must be there (ITK would fill the rest with zeros).
  const std::uintmax_t needed = std::uintmax_t(h.vox_offset) + voxels * std::uintmax_t(bits / 8);
  std::vector<char> none;
  const std::uintmax_t present = countBytes(path, needed, none);
  if (present < needed)
    throw InputError(path, "truncated: " + std::to_string(voxels) + " voxels of " + std::to_string(bits / 8) + " bytes from vox_offset " +
                               shortNumber(h.vox_offset) + " need " + std::to_string(needed) + " bytes, the file holds " +
                               std::to_string(present) + (isGzip(path) ? " (decompressed)" : ""));
  return facts;
}

} // namespace tv
