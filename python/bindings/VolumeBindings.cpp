// Volume, load/save, Transform, register, skeleton, surface_change.
#include "Bindings.h"
#include "PythonProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"
#include "Registration/RigidRegistration.h"
#include "Tumor/CurveSkeleton.h"
#include "Tumor/SurfaceChange.h"

#include <pybind11/stl.h>

namespace tv::python {

const Geometry& Volume::geometry() const {
  return std::visit([](const auto& i) -> const Geometry& { return i.geometry; }, image);
}
const ImageF& Volume::floatImage(const char* what) const {
  if (!std::holds_alternative<ImageF>(image)) throw py::type_error(std::string(what) + ": needs a float volume, not a mask");
  return std::get<ImageF>(image);
}
const ImageU8& Volume::maskImage(const char* what) const {
  if (!std::holds_alternative<ImageU8>(image)) throw py::type_error(std::string(what) + ": needs a mask (uint8 volume)");
  return std::get<ImageU8>(image);
}
VolumePtr makeVolume(ImageF image) { return std::make_shared<Volume>(Volume{std::move(image), 0}); }
VolumePtr makeVolume(ImageU8 image) { return std::make_shared<Volume>(Volume{std::move(image), 0}); }

namespace {

/// The voxels as a numpy array [k, j, i] sharing memory with the image, kept alive by `owner`.
template <typename T>
py::array viewOf(Image<T>& image, const py::object& owner) {
  const Geometry& g = image.geometry;
  const auto s = py::ssize_t(sizeof(T));
  return py::array_t<T>({py::ssize_t(g.size[2]), py::ssize_t(g.size[1]), py::ssize_t(g.size[0])},
                        {s * py::ssize_t(g.size[0] * g.size[1]), s * py::ssize_t(g.size[0]), s}, image.voxels.data(), owner);
}

Geometry geometryOf(const py::array& array, const py::object& spacing, const py::object& origin, const py::object& direction) {
  if (array.ndim() != 3) throw py::value_error("from_array: expected a 3-D array [k, j, i]");
  Geometry g;
  g.size = {std::size_t(array.shape(2)), std::size_t(array.shape(1)), std::size_t(array.shape(0))};
  g.spacing = toVec3(spacing, "spacing");
  g.origin = toVec3(origin, "origin");
  g.direction = direction.is_none() ? glm::dmat3(1.0) : toMat3(direction, "direction");
  for (int a = 0; a < 3; ++a)
    if (!(g.spacing[a] > 0) || !std::isfinite(g.spacing[a])) throw InputError("spacing", "must be positive and finite");
  return g;
}

/// Points (3,) or (N, 3) mapped by `f`, same shape back.
template <typename F>
py::array_t<double> mapPoints(const py::handle& points, F&& f) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a || a.size() % 3 != 0 || a.ndim() < 1 || a.shape(a.ndim() - 1) != 3)
    throw py::value_error("expected a point (3,) or points (N, 3)");
  py::array_t<double> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
  const double* in = a.data();
  double* o = out.mutable_data();
  for (py::ssize_t n = 0; n < a.size() / 3; ++n) {
    const glm::dvec3 p = f(glm::dvec3(in[3 * n], in[3 * n + 1], in[3 * n + 2]));
    for (int c = 0; c < 3; ++c) o[3 * n + c] = p[c];
  }
  return out;
}

py::array_t<double> matrixOf(const RigidTransform& t) {
  py::array_t<double> a({4, 4});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      a.mutable_at(r, c) = r == 3 ? (c == 3 ? 1.0 : 0.0) : c == 3 ? t.translation[r] : t.rotation[c][r];
  return a;
}

RigidTransform transformOf(const py::handle& matrix) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(matrix);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) throw py::value_error("Transform: expected a 4x4 matrix");
  RigidTransform t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.rotation[c][r] = a.at(r, c);
    t.translation[r] = a.at(r, 3);
  }
  return t;
}

RigidRegistrationSettings registrationSettings(const py::kwargs& options) {
  RigidRegistrationSettings s;
  for (auto item : options) {
    const std::string key = py::str(item.first);
    const py::handle v = item.second;
    if (key == "shrink_factors") s.shrinkFactors = v.cast<std::vector<unsigned>>();
    else if (key == "smoothing_sigmas_mm") s.smoothingSigmasMm = v.cast<std::vector<double>>();
    else if (key == "samples_per_level") s.samplesPerLevel = v.cast<unsigned>();
    else if (key == "histogram_bins") s.histogramBins = v.cast<unsigned>();
    else if (key == "iterations_per_level") s.iterationsPerLevel = v.cast<unsigned>();
    else if (key == "learning_rate") s.learningRate = v.cast<double>();
    else if (key == "minimum_step_length") s.minimumStepLength = v.cast<double>();
    else if (key == "relaxation_factor") s.relaxationFactor = v.cast<double>();
    else if (key == "fixed_resolution_matching_mm") s.fixedResolutionMatchingMm = v.cast<double>();
    else if (key == "bspline_moving_interpolation") s.bsplineMovingInterpolation = v.cast<bool>();
    else if (key == "random_seed") s.randomSeed = v.cast<unsigned>();
    else if (key == "minimum_overlap_fraction") s.minimumOverlapFraction = v.cast<double>();
    else throw InputError(key, "unknown registration option");
  }
  if (s.shrinkFactors.empty() || s.shrinkFactors.size() != s.smoothingSigmasMm.size())
    throw InputError("shrink_factors", "needs one smoothing sigma per level");
  return s;
}

} // namespace

py::dict surfaceChangeDict(const SurfaceChange& change) {
  const py::ssize_t n = py::ssize_t(change.vectors.size());
  py::array_t<double> positions({n, py::ssize_t(3)}), directions({n, py::ssize_t(3)}), lengths(n);
  py::array_t<bool> growth(n);
  for (py::ssize_t v = 0; v < n; ++v) {
    const ChangeVector& c = change.vectors[std::size_t(v)];
    for (int a = 0; a < 3; ++a) {
      positions.mutable_at(v, a) = c.position[a];
      directions.mutable_at(v, a) = c.direction[a];
    }
    lengths.mutable_at(v) = c.lengthMm;
    growth.mutable_at(v) = c.growth;
  }
  py::dict d;
  d["growth_voxels"] = change.growthVoxels;
  d["shrink_voxels"] = change.shrinkVoxels;
  d["median_mm"] = change.medianMm;
  d["max_mm"] = change.maxMm;
  d["vectors"] = change.vectors.size();
  d["skeleton_points"] = change.skeletonPoints;
  d["message"] = change.message;
  d["positions"] = positions;
  d["directions"] = directions;
  d["lengths_mm"] = lengths;
  d["growth"] = growth;
  return d;
}

void bindVolumes(py::module_& m) {
  py::class_<Volume, VolumePtr>(m, "Volume",
                                "A 3-D image with its geometry: LPS millimetres, world = origin + direction @ (spacing * ijk).")
      .def_property_readonly(
          "array",
          [](py::object self) {
            Volume& v = self.cast<Volume&>();
            return std::visit([&](auto& image) { return viewOf(image, self); }, v.image);
          },
          "numpy view of the voxels without copying, indexed [k, j, i] (as ITK's GetArrayViewFromImage); "
          "call modified() after writing into it")
      .def_property_readonly("shape", [](const Volume& v) {
        const Geometry& g = v.geometry();
        return py::make_tuple(g.size[2], g.size[1], g.size[0]);
      })
      .def_property_readonly("size", [](const Volume& v) {
        const Geometry& g = v.geometry();
        return py::make_tuple(g.size[0], g.size[1], g.size[2]);
      }, "voxels along i, j, k")
      .def_property_readonly("spacing", [](const Volume& v) { return toNumpy(v.geometry().spacing); }, "mm along i, j, k")
      .def_property_readonly("origin", [](const Volume& v) { return toNumpy(v.geometry().origin); }, "LPS mm of voxel (0, 0, 0)")
      .def_property_readonly("direction", [](const Volume& v) { return toNumpy(v.geometry().direction); },
                             "3x3, columns = the image axes i, j, k as LPS unit vectors")
      .def_property_readonly("is_mask", &Volume::isMask)
      .def("index_to_world", [](const Volume& v, const py::object& ijk) {
        return mapPoints(ijk, [&](const glm::dvec3& p) { return v.geometry().indexToWorld(p); });
      }, py::arg("ijk"), "(i, j, k) index point(s) -> LPS mm; (3,) or (N, 3)")
      .def("world_to_index", [](const Volume& v, const py::object& world) {
        return mapPoints(world, [&](const glm::dvec3& p) { return v.geometry().worldToIndex(p); });
      }, py::arg("world"), "LPS mm -> continuous (i, j, k)")
      .def("modified", [](Volume& v) { ++v.version; }, "say that the voxels changed (renderers rebuild their caches)")
      .def_static("from_array", [](const py::array& array, const py::object& spacing, const py::object& origin, const py::object& direction) {
        const Geometry g = geometryOf(array, spacing, origin, direction);
        if (array.dtype().is(py::dtype::of<std::uint8_t>())) {
          auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
          ImageU8 image(g);
          std::copy(a.data(), a.data() + a.size(), image.voxels.begin());
          return makeVolume(std::move(image));
        }
        auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
        if (!a) throw py::type_error("from_array: not convertible to float32");
        ImageF image(g);
        std::copy(a.data(), a.data() + a.size(), image.voxels.begin());
        return makeVolume(std::move(image));
      }, py::arg("array"), py::arg("spacing") = py::make_tuple(1.0, 1.0, 1.0), py::arg("origin") = py::make_tuple(0.0, 0.0, 0.0),
         py::arg("direction") = py::none(),
         "A volume from a [k, j, i] array (copied): uint8 gives a mask, anything else float32.")
      .def("__repr__", [](const Volume& v) {
        const Geometry& g = v.geometry();
        return "<tumorvis.Volume " + std::string(v.isMask() ? "uint8 " : "float32 ") + std::to_string(g.size[0]) + "x" +
               std::to_string(g.size[1]) + "x" + std::to_string(g.size[2]) + ">";
      });

  m.def("load", [](const std::string& path, const std::string& series, const py::object& progress) {
    return withProgress(progress, [&](ProgressReporter& p) { return makeVolume(loadVolume(describeVolumes(path, p), series, p)); });
  }, py::arg("path"), py::arg("series") = "", py::arg("progress") = py::none(),
        "A DICOM folder or file, or a NIfTI file, as a float volume (series: its UID when there are several).");
  m.def("load_mask", [](const std::string& path) {
    py::gil_scoped_release release;
    return makeVolume(readNiftiMask(path));
  }, py::arg("path"), "A NIfTI mask or label image as a uint8 volume.");
  m.def("save", [](const Volume& volume, const std::string& path, const py::object& progress) {
    if (!isNiftiPath(path)) throw InputError(path, "output must end in .nii or .nii.gz");
    checkOutputFile(path);
    return withProgress(progress, [&](ProgressReporter& p) {
      if (volume.isMask()) writeNifti(std::get<ImageU8>(volume.image), path, p);
      else writeNifti(std::get<ImageF>(volume.image), path, NiftiWriteOptions{}, p);
      return 0;
    });
  }, py::arg("volume"), py::arg("path"), py::arg("progress") = py::none(), "Writes NIfTI (atomically).");

  py::class_<Transform>(m, "Transform", "Rigid transform mapping fixed points to moving points (LPS mm), as ITK and Slicer read them.")
      .def(py::init([](const py::object& matrix) { return Transform{transformOf(matrix), {}, {}, {}}; }), py::arg("matrix"))
      .def_property_readonly("matrix", [](const Transform& t) { return matrixOf(t.transform); }, "4x4 homogeneous matrix")
      .def_readonly("metric", &Transform::metric, "final Mattes MI of the registration (None if loaded)")
      .def_readonly("iterations", &Transform::iterations)
      .def_readonly("seconds", &Transform::seconds)
      .def("apply", [](const Transform& t, const py::object& points) {
        return mapPoints(points, [&](const glm::dvec3& p) { return t.transform.apply(p); });
      }, py::arg("points"))
      .def("inverse", [](const Transform& t) { return Transform{t.transform.inverse(), {}, {}, {}}; })
      .def("save", [](const Transform& t, const std::string& path) {
        checkOutputFile(path);
        PendingFile pending(path);
        writeItkTransform(t.transform, pending.temporaryPath());
        pending.commit();
      }, py::arg("path"), "ITK transform file (.tfm or .h5)")
      .def_static("load", [](const std::string& path) { return Transform{readItkTransform(path), {}, {}, {}}; }, py::arg("path"));

  m.def("register", [](const Volume& fixed, const Volume& moving, const py::object& progress, const py::object& fixedMask,
                       const py::kwargs& options) {
    const RigidRegistrationSettings settings = registrationSettings(options);
    const ImageU8* mask = fixedMask.is_none() ? nullptr : &fixedMask.cast<const Volume&>().maskImage("fixed_mask");
    const ImageF& f = fixed.floatImage("register fixed");
    const ImageF& mv = moving.floatImage("register moving");
    const RigidRegistrationResult r =
        withProgress(progress, [&](ProgressReporter& p) { return registerRigid(f, mv, settings, p, mask); });
    return Transform{r.fixedToMoving, r.metricValue, r.iterations, r.seconds};
  }, py::arg("fixed"), py::arg("moving"), py::kw_only(), py::arg("progress") = py::none(), py::arg("fixed_mask") = py::none(),
        "Rigid Mattes-MI registration (Logic/Registration); options as RigidRegistrationSettings in snake_case.");

  m.def("skeleton", [](const Volume& mask) {
    const ImageU8& image = mask.maskImage("skeleton");
    py::gil_scoped_release release;
    return makeVolume(curveSkeleton(image));
  }, py::arg("mask"), "Curve skeleton (topology-preserving thinning), 1 = skeleton.");
  m.def("surface_change", [](const Volume& before, const Volume& after) {
    const ImageU8& b = before.maskImage("surface_change before");
    const ImageU8& a = after.maskImage("surface_change after");
    SurfaceChange change;
    {
      py::gil_scoped_release release;
      change = computeSurfaceChange(b, a);
    }
    return surfaceChangeDict(change);
  }, py::arg("before"), py::arg("after"),
        "Change vectors between two masks on one grid: the summary of `tumorvis change --json` plus the vectors as arrays.");
}

} // namespace tv::python
