// Comparison: the scripted TumorComparison module (Logic/Comparison/TumorComparison), the same
// state and renders the workstation's views use.
#include "Bindings.h"
#include "PythonProgress.h"

#include "Comparison/TumorComparison.h"
#include "Core/Error.h"
#include "Rendering/FrameReport.h"
#include "Rendering/VolumeRenderer.h"
#include "Tumor/OverlapStatistics.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tv::python {

namespace {

int regionCode(const py::handle& region) {
  if (py::isinstance<py::int_>(region)) {
    const int code = region.cast<int>();
    if (code < 1 || code > 7) throw InputError(std::to_string(code), "overlap region code outside 1..7");
    return code;
  }
  const std::string name = py::str(region);
  for (int code = 1; code < 8; ++code)
    if (name == overlapRegionName(code)) return code;
  throw InputError(name, "unknown overlap region (T1, T2, PET, T1+T2, T1+PET, T2+PET, T1+T2+PET)");
}

int sideOf(const py::handle& size) {
  if (py::isinstance<py::int_>(size)) return size.cast<int>();
  const auto wh = size.cast<std::pair<int, int>>();
  return std::max(wh.first, wh.second);
}

std::pair<int, int> sizeOf(const py::handle& size) {
  const auto wh = py::isinstance<py::int_>(size) ? std::pair{size.cast<int>(), size.cast<int>()} : size.cast<std::pair<int, int>>();
  if (wh.first < 1 || wh.second < 1 || wh.first > 8192 || wh.second > 8192)
    throw InputError("size", "each side must be within 1..8192");
  return wh;
}

py::array_t<std::uint8_t> rgbaOf(const RenderResult& r) {
  const std::vector<std::uint8_t> rgb = toSrgb8(r);
  py::array_t<std::uint8_t> a({py::ssize_t(r.height), py::ssize_t(r.width), py::ssize_t(4)});
  std::uint8_t* out = a.mutable_data();
  for (std::size_t n = 0; n < r.color.size(); ++n) {
    for (int c = 0; c < 3; ++c) out[4 * n + std::size_t(c)] = rgb[3 * n + std::size_t(c)];
    out[4 * n + 3] = std::uint8_t(std::lround(std::clamp(r.color[n].a, 0.f, 1.f) * 255.f));
  }
  return a;
}

/// A rendered view: the image and, for the closeup, the lens circle in pixels.
py::dict viewDict(const RenderResult& r, double totalMs, const Camera& camera, const ComparisonState& state) {
  py::dict d;
  d["image"] = rgbaOf(r);
  py::array_t<float> depth({py::ssize_t(r.height), py::ssize_t(r.width)});
  std::copy(r.depth.begin(), r.depth.end(), depth.mutable_data());
  d["depth"] = depth;
  d["frame"] = fromJsonText(frameReport(r, totalMs).dump());
  const glm::dvec3 lens = projectedSphere(camera, r.width, r.height, state.lensCentre, state.lensRadiusMm);
  d["lens_circle"] = py::make_tuple(lens.x, lens.y, lens.z); // centre x, y and radius in pixels
  return d;
}

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

py::dict stateDict(const ComparisonState& s) {
  py::dict d;
  d["timepoint"] = s.timePoint;
  d["lens_center"] = toNumpy(s.lensCentre);
  d["lens_radius_mm"] = s.lensRadiusMm;
  py::list selected;
  for (int code = 1; code < 8; ++code)
    if (s.selected[std::size_t(code)]) selected.append(overlapRegionName(code));
  d["selected"] = selected;
  d["overlap_mode"] = s.overlapMode;
  d["azimuth"] = s.azimuthDeg;
  d["elevation"] = s.elevationDeg;
  d["zoom"] = s.zoom;
  d["cursor"] = s.cursorValid ? py::object(toNumpy(s.cursor)) : py::object(py::none());
  return d;
}

} // namespace

void bindComparison(py::module_& m) {
  py::class_<TumorComparison, std::shared_ptr<TumorComparison>> comparison(m, "Comparison",
      "The scripted TumorComparison module: lens, selection, time point, camera, and the views' renders.");
  // The one lens rule (Logic's LinkedState): what the GUI clamps to and the CLI refuses beyond.
  comparison.attr("LENS_RADIUS_RANGE_MM") = py::make_tuple(LinkedState::kLensRadiusMinMm, LinkedState::kLensRadiusMaxMm);
  comparison
      .def(py::init([](const py::object& study, const py::object& transforms, const py::object& progress) {
        // A tumorvis.Study (its folder and transforms) or a study folder.
        std::string folder, transformsFolder;
        if (py::hasattr(study, "root")) {
          folder = study.attr("root").cast<std::string>();
          const py::object t = study.attr("transforms_folder");
          if (!t.is_none()) transformsFolder = t.cast<std::string>();
        } else {
          folder = py::str(study);
        }
        if (!transforms.is_none()) transformsFolder = py::str(transforms);
        auto c = std::make_shared<TumorComparison>();
        withProgress(progress, [&](ProgressReporter& p) {
          c->loadStudy(folder, transformsFolder, p);
          return 0;
        });
        return c;
      }), py::arg("study"), py::arg("transforms") = py::none(), py::kw_only(), py::arg("progress") = py::none())
      .def_static("from_volumes", [](const Volume& context, const Volume& index) {
        auto c = std::make_shared<TumorComparison>();
        c->load(context.floatImage("Comparison context"), index.maskImage("Comparison index"));
        return c;
      }, py::arg("context"), py::arg("index"), "a context volume and a tumor index on its grid")
      .def_property_readonly("state", [](const TumorComparison& c) { return stateDict(c.state()); })
      .def("set_lens", [](TumorComparison& c, const py::object& center, const py::object& radius) {
        c.setLens(center.is_none() ? c.state().lensCentre : toVec3(center, "lens center"),
                  radius.is_none() ? c.state().lensRadiusMm : radius.cast<double>());
      }, py::arg("center") = py::none(), py::arg("radius_mm") = py::none(),
         "None keeps the current value; the radius within LENS_RADIUS_RANGE_MM (else InputError)")
      .def("select", [](TumorComparison& c, const py::iterable& regions) {
        std::array<bool, 8> selected{};
        for (auto r : regions) selected[std::size_t(regionCode(r))] = true;
        c.setSelected(selected);
      }, py::arg("regions"), "exactly these overlap regions (names 'T1+T2' ... or codes 1..7) opaque in the closeup")
      .def("set_timepoint", [](TumorComparison& c, int timePoint) { c.setTimePoint(timePoint); }, py::arg("n"), "0 or 1: whose masks the views show")
      .def("set_mode", [](TumorComparison& c, const std::string& mode) {
        if (mode != "overlaps" && mode != "masks") throw InputError(mode, "ring mode must be 'overlaps' or 'masks'");
        c.setOverlapMode(mode == "overlaps");
      }, py::arg("mode"))
      .def("orbit", [](TumorComparison& c, double azimuth, double elevation) { c.setOrbit(azimuth, elevation); }, py::arg("az"),
           py::arg("el"), "degrees: any finite azimuth, elevation within -89..89")
      .def("set_cursor", [](TumorComparison& c, const py::object& point) {
        if (point.is_none()) c.clearCursor();
        else c.setCursor(toVec3(point, "cursor"));
      }, py::arg("point"), "None: no cursor (the 2D views pass through the lens centre)")
      .def("regions_in_lens", [](const TumorComparison& c) {
        const std::array<bool, 8> in = c.regionsInLens();
        py::list l;
        for (int code = 1; code < 8; ++code)
          if (in[std::size_t(code)]) l.append(overlapRegionName(code));
        return l;
      })
      .def("union_center", [](const TumorComparison& c) { return toNumpy(c.unionCentre()); })
      .def("render_context", [](TumorComparison& c, const py::object& size, double step, const py::object& progress) {
        const auto [w, h] = sizeOf(size);
        return withProgress(progress, [&](ProgressReporter& p) {
          const auto start = std::chrono::steady_clock::now();
          RenderResult r = c.renderContextView(w, h, step, p);
          const double ms = since(start);
          py::gil_scoped_acquire gil;
          return viewDict(r, ms, c.contextCamera(), c.state());
        });
      }, py::arg("size") = py::make_tuple(256, 256), py::arg("step_mm") = 0.0, py::kw_only(), py::arg("progress") = py::none(),
         "tumor context view: dict image (H x W x 4 uint8), depth, frame, lens_circle (x, y, r px)")
      .def("render_closeup", [](TumorComparison& c, const py::object& size, double step, const py::object& progress) {
        const auto [w, h] = sizeOf(size);
        return withProgress(progress, [&](ProgressReporter& p) {
          const auto start = std::chrono::steady_clock::now();
          CloseupResult r = c.renderCloseup(w, h, step, p);
          const double ms = since(start);
          py::gil_scoped_acquire gil;
          py::dict d = viewDict(r.image, ms, c.closeupCamera(), c.state());
          py::array_t<float> outer({py::ssize_t(r.image.height), py::ssize_t(r.image.width)});
          std::copy(r.outerDepth.begin(), r.outerDepth.end(), outer.mutable_data());
          d["outer_depth"] = outer;
          return d;
        });
      }, py::arg("size") = py::make_tuple(256, 256), py::arg("step_mm") = 0.0, py::kw_only(), py::arg("progress") = py::none(),
         "tumor intersection closeup, as render_context plus outer_depth")
      .def("render_slices", [](const TumorComparison& c, const py::object& size, bool annotate) {
        const int side = sideOf(size);
        py::dict views;
        const std::pair<const char*, SliceAxis> axes[3] = {
            {"axial", SliceAxis::Axial}, {"coronal", SliceAxis::Coronal}, {"sagittal", SliceAxis::Sagittal}};
        for (const auto& [name, axis] : axes) {
          SliceResult s;
          {
            py::gil_scoped_release release;
            s = c.renderSlice(axis, annotate, side);
          }
          py::array_t<std::uint8_t> rgb({py::ssize_t(s.image.height), py::ssize_t(s.image.width), py::ssize_t(3)});
          std::copy(s.image.rgb.begin(), s.image.rgb.end(), rgb.mutable_data());
          py::dict v;
          v["image"] = rgb;
          v["pixel_spacing"] = s.grid.pixelSpacing;
          v["origin"] = toNumpy(s.grid.origin);
          v["right"] = toNumpy(s.grid.right);
          v["down"] = toNumpy(s.grid.down);
          v["position"] = s.annotation.position;
          v["slice"] = s.annotation.slice;
          v["edges"] = py::make_tuple(std::string(1, s.annotation.left), std::string(1, s.annotation.right),
                                      std::string(1, s.annotation.top), std::string(1, s.annotation.bottom));
          views[name] = v;
        }
        return views;
      }, py::arg("size") = 256, py::arg("annotate") = false,
         "the 2D views through the cursor (or lens centre): {axial, coronal, sagittal: {image H x W x 3, ...}}")
      .def("ring", [](const TumorComparison& c) {
        const RingDiagram ring = c.ring(1.0);
        py::list bands;
        for (const RingBand& b : ring.bands) {
          py::dict d;
          d["region"] = c.state().overlapMode ? py::str(overlapRegionName(b.code)) : py::str(overlapRegionName(b.mask));
          d["code"] = b.code;
          d["mask"] = b.mask;
          d["start_rad"] = b.startRad;
          d["end_rad"] = b.endRad;
          d["inner_radius"] = b.innerRadius;
          d["outer_radius"] = b.outerRadius;
          d["area"] = b.area();
          bands.append(d);
        }
        const TimePointOverlap& t = c.statistics().timePoints[std::size_t(c.state().timePoint)];
        py::dict sizes;
        for (int code = 1; code < 8; ++code) {
          py::dict s;
          s["voxels"] = t.regions[std::size_t(code)].voxels;
          s["ml"] = t.regions[std::size_t(code)].ml;
          sizes[overlapRegionName(code)] = s;
        }
        py::dict d;
        d["mode"] = c.state().overlapMode ? "overlaps" : "masks";
        d["bands"] = bands;
        d["regions"] = sizes;
        return d;
      }, "the overlap ring of the shown time point: bands (radius 1) and region sizes");
}

} // namespace tv::python
