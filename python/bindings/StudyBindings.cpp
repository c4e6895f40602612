// Study (study.json), TumorIndex: statistics, ellipsoids, components, surface change.
#include "Bindings.h"
#include "PythonProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Tumor/Components.h"
#include "Tumor/IndexRegions.h"
#include "Tumor/MinimumVolumeEllipsoid.h"
#include "Tumor/OverlapStatistics.h"
#include "Tumor/OverlapStatisticsJson.h"
#include "Tumor/StudyTumorIndex.h"
#include "Tumor/SurfaceChange.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace tv::python {

namespace {

struct Study {
  StudyManifest manifest;
  std::string transforms; ///< folder of *_from_reference.tfm, empty: register
};

/// A tumor index; from a study it also holds the transforms it was built with.
struct TumorIndex {
  VolumePtr index;
  std::optional<StudyManifest> study;
  std::optional<StudyTumorIndex> built; ///< with `index` moved out
};

int timePointOf(const Study& s, const py::object& tp) {
  if (py::isinstance<py::str>(tp)) {
    const std::string name = tp.cast<std::string>();
    for (int t = 0; t < 2; ++t)
      if (s.manifest.timePoints[std::size_t(t)].name == name) return t;
    throw InputError(name, "no such time point in " + s.manifest.root + "/study.json");
  }
  const int t = tp.cast<int>();
  if (t < 0 || t > 1) throw InputError(std::to_string(t), "time point must be 0 or 1 (or its name)");
  return t;
}

int kindOf(const std::string& role) {
  for (int k = 0; k < 3; ++k)
    if (role == seriesKindName(k)) return k;
  throw InputError(role, "unknown series role (T1, T2, PET)");
}

const ImageU8& indexImage(const TumorIndex& t) { return t.index->maskImage("tumor index"); }

/// The index cut to the box around its tumor voxels (world positions unchanged): components of
/// a region then cost the box, not the whole reference grid (0.7 s per region on the sample).
struct TumorBox {
  ImageU8 part;
  VoxelBox box;
};
TumorBox tumorBox(const ImageU8& index) {
  TumorBox b{{}, boundingBox(index, 1)};
  if (b.box.empty()) b.box = VoxelBox{{0, 0, 0}, {0, 0, 0}};
  b.part = crop(index, b.box);
  return b;
}

py::dict ellipsoidDict(const std::string& region, std::size_t voxels, const Ellipsoid& e) {
  py::dict d; // the keys of `tumorvis ellipsoids --json`, plus the axes as a matrix
  d["region"] = region;
  d["voxels"] = voxels;
  d["center"] = toNumpy(e.center);
  d["radii"] = toNumpy(e.radii);
  d["axes"] = toNumpy(e.axes); // columns: the unit axes, matching radii
  d["volume_mm3"] = e.volumeMm3;
  d["iterations"] = e.iterations;
  d["converged"] = e.converged;
  return d;
}

py::list ellipsoidsOf(const TumorIndex& t, const py::object& region, double tolerance) {
  MveeSettings settings;
  settings.tolerance = tolerance;
  const std::vector<IndexRegion> regions =
      region.is_none() ? indexRegions() : std::vector<IndexRegion>{indexRegion(region.cast<std::string>())};
  struct Found {
    std::string region;
    std::size_t voxels;
    Ellipsoid ellipsoid;
  };
  std::vector<Found> found;
  {
    py::gil_scoped_release release;
    const ImageU8 index = tumorBox(indexImage(t)).part;
    for (const IndexRegion& r : regions)
      for (const Component& c : connectedComponents(regionMask(index, r))) {
        try {
          found.push_back({r.name, c.voxels.size(), componentEllipsoid(c.voxels, index.geometry, settings)});
        } catch (const InputError& error) { // e.g. qhull's: say which region and component
          throw InputError("tumor index", "region " + r.name + ", component of " + std::to_string(c.voxels.size()) +
                                              " voxels: " + error.what());
        }
      }
  }
  py::list out;
  for (const Found& f : found) out.append(ellipsoidDict(f.region, f.voxels, f.ellipsoid));
  return out;
}

py::list componentsOf(const TumorIndex& t, const std::string& region) {
  const ImageU8& index = indexImage(t);
  const IndexRegion r = indexRegion(region);
  std::vector<Component> components;
  VoxelBox box;
  {
    py::gil_scoped_release release;
    const TumorBox b = tumorBox(index);
    box = b.box;
    components = connectedComponents(regionMask(b.part, r));
  }
  py::list out;
  for (const Component& c : components) {
    const py::ssize_t n = py::ssize_t(c.voxels.size());
    py::array_t<int> ijk({n, py::ssize_t(3)});
    glm::dvec3 sum(0.0);
    for (py::ssize_t v = 0; v < n; ++v) {
      std::array<int, 3> p = c.voxels[std::size_t(v)];
      for (int a = 0; a < 3; ++a) ijk.mutable_at(v, a) = p[std::size_t(a)] += box.lo[std::size_t(a)]; // full-grid indices
      sum += index.geometry.indexToWorld(glm::dvec3(p[0], p[1], p[2]));
    }
    py::dict d;
    d["region"] = region;
    d["voxels"] = c.voxels.size();
    d["ml"] = double(c.voxels.size()) * index.geometry.spacing.x * index.geometry.spacing.y * index.geometry.spacing.z / 1000.0;
    d["centroid"] = toNumpy(n ? sum / double(n) : sum);
    d["indices"] = ijk;
    out.append(d);
  }
  return out;
}

/// The T1, T2 or PET mask of one time point as a 0/1 mask on the index grid.
ImageU8 bitMask(const ImageU8& index, int kind, int tp) {
  ImageU8 m(index.geometry, 0);
  const int bit = tumorIndexBit(kind, tp);
  for (std::size_t n = 0; n < index.voxels.size(); ++n) m.voxels[n] = (index.voxels[n] >> bit) & 1;
  return m;
}

std::string resolveTransforms(const std::string& root, const std::string& transforms) {
  if (transforms.empty()) return "";
  const fs::path p(transforms);
  // A relative folder that exists inside the study (the sample's "truth") is taken from there.
  if (p.is_relative() && fs::is_directory(fs::path(root) / p)) return (fs::path(root) / p).string();
  if (!fs::is_directory(p)) throw InputError(transforms, "no such transforms folder");
  return p.string();
}

} // namespace

void bindStudies(py::module_& m) {
  py::class_<TumorIndex, std::shared_ptr<TumorIndex>>(m, "TumorIndex",
      "The tumor index: one uint8 voxel per reference voxel, bit 0 T1, 1 T2, 2 PET at time point 1, bits 3-5 at time point 2.")
      .def(py::init([](const Volume& index) {
        const ImageU8& image = index.maskImage("TumorIndex");
        return std::make_shared<TumorIndex>(TumorIndex{makeVolume(image), {}, {}});
      }), py::arg("index"))
      .def_static("load", [](const std::string& path) {
        return std::make_shared<TumorIndex>(TumorIndex{
            makeVolume(readNiftiLabels(path, 63, "not a tumor index: its six bits are T1, T2, PET at two time points")), {}, {}});
      }, py::arg("path"))
      .def_readonly("volume", &TumorIndex::index, "the index as a uint8 Volume on the reference grid")
      .def("statistics", [](const TumorIndex& t) {
        const OverlapStatistics s = computeOverlapStatistics(indexImage(t));
        return fromJsonText(overlapStatisticsJson(s).dump());
      }, "The dict `tumorvis stats --json` prints.")
      .def("ellipsoids", &ellipsoidsOf, py::arg("region") = py::none(), py::arg("tolerance") = 1e-4,
           "Minimum-volume ellipsoids of the components of a region (None: every region), as `tumorvis ellipsoids --json`.")
      .def("components", &componentsOf, py::arg("region"), "26-connected components of a region, largest first.")
      .def("mask", [](const TumorIndex& t, const std::string& region) { return makeVolume(regionMask(indexImage(t), indexRegion(region))); },
           py::arg("region"), "0/1 mask of a region (T1, T2-2, T1+T2+PET, ...)")
      .def("surface_change", [](const TumorIndex& t, const std::string& role) {
        const int kind = kindOf(role);
        const ImageU8& index = indexImage(t);
        SurfaceChange change;
        {
          py::gil_scoped_release release;
          change = computeSurfaceChange(bitMask(index, kind, 0), bitMask(index, kind, 1));
        }
        return surfaceChangeDict(change);
      }, py::arg("role"), "Surface change of the T1, T2 or PET mask from time point 1 to 2 (as `tumorvis change --study`).")
      .def_property_readonly("transforms", [](const TumorIndex& t) {
        py::dict d;
        if (!t.built || !t.study) return d;
        for (int bit = 0; bit < kTumorIndexBits; ++bit) {
          const RigidRegistrationResult& r = t.built->registrations[std::size_t(bit)];
          Transform tr{t.built->referenceToSeries[std::size_t(bit)], {}, {}, {}};
          if (!r.log.empty()) tr = Transform{r.fixedToMoving, r.metricValue, r.iterations, r.seconds};
          d[py::str(t.study->timePoints[std::size_t(bit / 3)].name + "_" + seriesKindName(bit % 3))] = tr;
        }
        return d;
      }, "reference -> series transforms by '<tp>_<role>' (the names of *_from_reference.tfm)")
      .def("save_transforms", [](const TumorIndex& t, const std::string& folder) {
        if (!t.built || !t.study) throw InputError(folder, "this tumor index was not built from a study");
        StudyTumorIndex copy = *t.built;
        writeStudyTransforms(*t.study, copy, folder);
      }, py::arg("folder"), "writes <tp>_<role>_from_reference.tfm (what Study.open(..., transforms=) reads)")
      .def("save", [](const TumorIndex& t, const std::string& path) {
        if (!isNiftiPath(path)) throw InputError(path, "output must end in .nii or .nii.gz");
        checkOutputFile(path);
        writeNifti(indexImage(t), path);
      }, py::arg("path"));

  py::class_<Study>(m, "Study", "A study folder with its manifest study.json (sample-data, study import).")
      .def_static("open", [](const std::string& folder, const py::object& transforms) {
        Study s{readStudyManifest(folder), ""};
        if (!transforms.is_none()) s.transforms = resolveTransforms(s.manifest.root, py::str(transforms).cast<std::string>());
        return s;
      }, py::arg("folder"), py::arg("transforms") = py::none(),
         "transforms: a folder of <tp>_<role>_from_reference.tfm (relative: inside the study if it exists there, "
         "e.g. 'truth'); None: tumor_index() registers")
      .def_property_readonly("root", [](const Study& s) { return s.manifest.root; })
      .def_property_readonly("transforms_folder", [](const Study& s) { return s.transforms.empty() ? py::object(py::none()) : py::str(s.transforms); })
      .def_property_readonly("patient", [](const Study& s) {
        py::dict d;
        d["name"] = s.manifest.patientName;
        d["id"] = s.manifest.patientId;
        return d;
      })
      .def_property_readonly("timepoints", [](const Study& s) {
        py::list l;
        for (const StudyTimePoint& t : s.manifest.timePoints) l.append(t.name);
        return l;
      })
      .def("series_info", [](const Study& s, const py::object& tp, const std::string& role) {
        const StudySeriesEntry& e = s.manifest.timePoints[std::size_t(timePointOf(s, tp))].series[std::size_t(kindOf(role))];
        py::dict d;
        d["folder"] = e.folder;
        d["uid"] = e.uid;
        d["modality"] = e.modality;
        d["description"] = e.description;
        d["mask"] = e.mask.empty() ? py::object(py::none()) : py::str(e.mask);
        return d;
      }, py::arg("tp"), py::arg("role"))
      .def("series", [](const Study& s, const py::object& tp, const std::string& role, const py::object& progress) {
        const StudySeriesEntry& e = s.manifest.timePoints[std::size_t(timePointOf(s, tp))].series[std::size_t(kindOf(role))];
        return withProgress(progress, [&](ProgressReporter& p) { return makeVolume(loadVolume(describeVolumes(e.folder, p), e.uid, p)); });
      }, py::arg("tp"), py::arg("role"), py::arg("progress") = py::none(), "The series (0/1 or 'tp1', and 'T1', 'T2', 'PET') as a float volume")
      .def("mask", [](const Study& s, const py::object& tp, const std::string& role) {
        const StudySeriesEntry& e = s.manifest.timePoints[std::size_t(timePointOf(s, tp))].series[std::size_t(kindOf(role))];
        if (e.mask.empty()) throw InputError(s.manifest.root + "/study.json", "no mask for " + role);
        py::gil_scoped_release release;
        return makeVolume(readNiftiMask(e.mask));
      }, py::arg("tp"), py::arg("role"), "The mask in the space of its own series")
      .def("tumor_index", [](const Study& s, const py::object& progress, const py::kwargs& options) {
        StudyTumorIndexOptions o;
        o.transformsFolder = s.transforms;
        if (options.contains("pet_resolution_matching_mm")) o.petResolutionMatchingMm = options["pet_resolution_matching_mm"].cast<double>();
        StudyTumorIndex built = withProgress(progress, [&](ProgressReporter& p) { return buildStudyTumorIndex(s.manifest, o, p); });
        VolumePtr index = makeVolume(std::move(built.index));
        return std::make_shared<TumorIndex>(TumorIndex{index, s.manifest, std::move(built)});
      }, py::kw_only(), py::arg("progress") = py::none(),
         "Every series mapped to the reference T1 (registered, unless the study was opened with transforms), masks resampled.");
}

} // namespace tv::python
