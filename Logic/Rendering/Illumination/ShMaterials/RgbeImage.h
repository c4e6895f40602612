#pragma once
/// Radiance RGBE (.hdr) images: the HDR light probes of sh-materials.
///
/// Written by hand rather than through VTK's vtkHDRReader: the probe is read in Logic (by
/// the model, the reference renderer, the CLI, the workstation and Python alike) and Logic
/// links no VTK (the build checks it); ITK 5.2 has no Radiance reader. The format is small:
/// a text header ("#?RADIANCE" or "#?RGBE", FORMAT=32-bit_rle_rgbe, a blank line), the
/// resolution line "-Y H +X W" (top row first, left to right: the only orientation light
/// probes use), then per row either the adaptive run-length scheme (rows 8..32767 wide) or
/// flat 4-byte pixels.
#include <string>
#include <vector>

namespace tv {

struct RgbeImage {
  int width = 0, height = 0;
  std::vector<float> rgb; ///< linear radiance, row-major, top row first, 3 floats per pixel

  /// One-line tv::InputError naming the file for anything that is not a complete RGBE image.
  static RgbeImage read(const std::string& path);
  /// The same from the file's bytes (`source` names it in errors).
  static RgbeImage parse(const std::string& bytes, const std::string& source);
};

} // namespace tv
