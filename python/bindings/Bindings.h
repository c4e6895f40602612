#pragma once
/// Shared pieces of the tumorvis Python module: the Volume every function takes and returns,
/// conversions between glm and numpy, and the bind functions of each part.
#include "Core/Image.h"
#include "Core/RigidTransform.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace tv {
struct SurfaceChange;
}

namespace tv::python {

namespace py = pybind11;

/// A Logic image (float voxels, or uint8 for masks and tumor indices) owned by Python.
/// `array` views its voxels without copying, as [k, j, i] (ITK's GetArrayViewFromImage).
struct Volume {
  std::variant<ImageF, ImageU8> image;
  /// Bumped by modified(): the renderer's caches key on it (in-place edits of `array`).
  std::uint64_t version = 0;

  const Geometry& geometry() const;
  bool isMask() const { return std::holds_alternative<ImageU8>(image); }
  const ImageF& floatImage(const char* what) const; ///< TypeError for a mask
  const ImageU8& maskImage(const char* what) const; ///< TypeError for a float volume
};
using VolumePtr = std::shared_ptr<Volume>;
VolumePtr makeVolume(ImageF image);
VolumePtr makeVolume(ImageU8 image);

/// A rigid transform (fixed -> moving points, ITK convention) and, when it came from a
/// registration, its result.
struct Transform {
  RigidTransform transform;
  std::optional<double> metric;
  std::optional<unsigned> iterations;
  std::optional<double> seconds;
};

py::array_t<double> toNumpy(const glm::dvec3& v);
py::array_t<double> toNumpy(const glm::dmat3& m); ///< row-major 3x3: m[r][c] = glm m[c][r]
glm::dvec3 toVec3(const py::handle& sequence, const char* what);
glm::dmat3 toMat3(const py::handle& matrix, const char* what);
/// A Python object parsed from JSON text (dicts, lists, numbers, None for null).
py::object fromJsonText(const std::string& text);

/// The summary of `tumorvis change --json` plus the vectors as numpy arrays.
py::dict surfaceChangeDict(const SurfaceChange& change);

void bindVolumes(py::module_& m);
void bindStudies(py::module_& m);
void bindRendering(py::module_& m);
void bindComparison(py::module_& m);

} // namespace tv::python
