// RenderResult, Renderer (keeps its effect graph between calls), IlluminationLab.
#include "Bindings.h"
#include "PythonProgress.h"

#include "Core/Error.h"
#include "Core/MemoryLimits.h"
#include "Core/PendingFile.h"
#include "IO/PngIO.h"
#include "Lab/IlluminationLab.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/FrameReport.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

namespace tv::python {

namespace {

/// The CLI's limits (CommandRender): longest side, and frame buffers per pixel.
constexpr int kMaxRenderSide = 8192;
constexpr std::size_t kRenderBytesPerPixel = 48;

IlluminationModel modelOf(const std::string& name) {
  const auto model = modelByName(name);
  if (!model) throw InputError(name, "unknown model (" + modelNames() + ")");
  return *model;
}

std::pair<int, int> sizeOf(const py::handle& size) {
  const auto wh = size.cast<std::pair<int, int>>();
  for (int v : {wh.first, wh.second})
    if (v < 1 || v > kMaxRenderSide)
      throw InputError("size", "each side must be within 1.." + std::to_string(kMaxRenderSide));
  checkAllocation("size " + std::to_string(wh.first) + "x" + std::to_string(wh.second),
                  {std::size_t(wh.first), std::size_t(wh.second), 1}, kRenderBytesPerPixel);
  return wh;
}

std::pair<double, double> angles(const py::handle& pair, const char* what) {
  const auto p = pair.cast<std::pair<double, double>>();
  for (double v : {p.first, p.second})
    if (!std::isfinite(v) || v < -360 || v > 360) throw InputError(what, "angles must be within -360..360");
  return p;
}

/// "name=value,..." for applyKnobs from a dict or a string.
std::string knobText(const py::handle& knobs) {
  if (py::isinstance<py::str>(knobs)) return knobs.cast<std::string>();
  std::ostringstream text;
  text.precision(17);
  bool first = true;
  for (auto item : knobs.cast<py::dict>()) {
    text << (first ? "" : ",") << py::str(item.first).cast<std::string>() << "=" << item.second.cast<double>();
    first = false;
  }
  return text.str();
}

/// A rendered frame: pixels and the frame's report.
struct Frame {
  RenderResult result;
  double totalMs = 0;
};

py::array_t<std::uint8_t> imageOf(const RenderResult& r) {
  const std::vector<std::uint8_t> rgb = toSrgb8(r);
  py::array_t<std::uint8_t> a({py::ssize_t(r.height), py::ssize_t(r.width), py::ssize_t(4)});
  std::uint8_t* out = a.mutable_data();
  for (std::size_t n = 0; n < r.color.size(); ++n) {
    for (int c = 0; c < 3; ++c) out[4 * n + std::size_t(c)] = rgb[3 * n + std::size_t(c)];
    out[4 * n + 3] = std::uint8_t(std::lround(std::clamp(r.color[n].a, 0.f, 1.f) * 255.f));
  }
  return a;
}

struct Renderer {
  VolumePtr volume;
  RenderRequest request;
  std::unique_ptr<EffectGraph> graph = std::make_unique<EffectGraph>();
  double azimuth = 0, elevation = 0, zoom = 1;
  std::optional<std::pair<double, double>> light;
  bool lightPlaced = false; ///< a light fixed in the scene (light volumes) is placed at the first view

  void configure(const py::kwargs& settings) {
    for (auto item : settings) {
      const std::string key = py::str(item.first);
      const py::handle v = item.second;
      if (key == "tf") request.transferFunction = TransferFunction::load(v.cast<std::string>());
      else if (key == "model") request.model = modelOf(v.cast<std::string>());
      else if (key == "size") std::tie(request.width, request.height) = sizeOf(v);
      else if (key == "view") std::tie(azimuth, elevation) = angles(v, "view");
      else if (key == "zoom") {
        zoom = v.cast<double>();
        if (!(zoom >= 1e-3 && zoom <= 1e3)) throw InputError("zoom", "must be within 0.001..1000");
      } else if (key == "light") light = v.is_none() ? std::nullopt : std::optional(angles(v, "light"));
      else if (key == "knobs") {
        if (!v.is_none()) applyKnobs(request, knobText(v));
      } else if (key == "ssao") request.screenSpace.ssao = v.cast<bool>();
      else if (key == "depth_darkening") request.screenSpace.depthDarkening = v.cast<bool>();
      else if (key == "contours") request.screenSpace.contours = v.cast<bool>();
      else if (key == "threads") request.threads = v.cast<int>();
      else if (key == "probe") { // sh-materials: a lat-long .png or .hdr (or sky, studio); None: the probe knob
        request.shMaterials.probePath = v.is_none() ? std::string() : v.cast<std::string>();
        if (!request.shMaterials.probePath.empty()) LightProbe::load(request.shMaterials.probePath); // InputError now, naming the file
      }
      else if (key == "task") {
        const std::string task = v.cast<std::string>();
        if (task == "relative-depth") request.task = ViewingTask::RelativeDepth;
        else if (task == "absolute-depth") request.task = ViewingTask::AbsoluteDepth;
        else if (task == "relative-size") request.task = ViewingTask::RelativeSize;
        else throw InputError(task, "unknown task (relative-depth, absolute-depth, relative-size)");
      } else throw InputError(key, "unknown render setting (tf, model, size, view, zoom, light, knobs, ssao, "
                                   "depth_darkening, contours, threads, task, probe)");
      if (key == "light" || key == "model") lightPlaced = false;
    }
  }

  Frame render(ProgressReporter& progress) {
    request.volume = &std::get<ImageF>(volume->image);
    request.volumeVersion = volume->version;
    request.camera = framingCamera(volume->geometry(), azimuth, elevation, zoom);
    if (!lightPlaced) {
      request.lights = {light ? RenderLight{light->first, light->second, glm::dvec3(1.0), 1.0} : RenderLight{}};
      // As `tumorvis render`: the model's light policy (a light of the scene stays where the
      // first view put it and an orbit moves only the camera).
      request.lights = lightsFor(request.model, request.lights, request.camera);
      lightPlaced = true;
    }
    const auto start = std::chrono::steady_clock::now();
    Frame f{renderVolume(request, *graph, progress), 0};
    f.totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return f;
  }
};

py::dict countersOf(const EffectGraph& g) {
  const EffectGraph::Counters& c = g.counters();
  py::dict d;
  d["table"] = c.tableBuilds;
  d["gradients"] = c.gradientBuilds;
  d["normals"] = c.normalBuilds;
  d["bricks"] = c.brickBuilds;
  d["brick_classes"] = c.brickClassBuilds;
  d["cell_occupancy"] = c.cellOccupancyBuilds;
  d["light_volume"] = c.lightVolumeBuilds;
  d["sh_volume"] = c.shVolumeBuilds;
  d["ao_histograms"] = c.aoHistogramBuilds;
  d["ao_table"] = c.aoTableBuilds;
  return d;
}

py::dict knobsOfRequest(const RenderRequest& r, IlluminationModel model) {
  py::dict d;
  for (const ModelKnob* k : knobsOf(model)) d[k->name] = k->get(r);
  return d;
}

} // namespace

void bindRendering(py::module_& m) {
  py::class_<Frame, std::shared_ptr<Frame>>(m, "RenderResult", "One rendered frame.")
      .def_property_readonly("image", [](const Frame& f) { return imageOf(f.result); },
                             "H x W x 4 uint8: sRGB over black (as the PNG), alpha = coverage")
      .def_property_readonly("linear", [](const Frame& f) {
        const RenderResult& r = f.result;
        py::array_t<float> a({py::ssize_t(r.height), py::ssize_t(r.width), py::ssize_t(4)});
        std::memcpy(a.mutable_data(), r.color.data(), r.color.size() * sizeof(glm::vec4));
        return a;
      }, "H x W x 4 float32: premultiplied linear RGBA")
      .def_property_readonly("depth", [](const Frame& f) {
        const RenderResult& r = f.result;
        py::array_t<float> a({py::ssize_t(r.height), py::ssize_t(r.width)});
        std::memcpy(a.mutable_data(), r.depth.data(), r.depth.size() * sizeof(float));
        return a;
      }, "H x W float32: mm from the eye, inf where no surface")
      .def_property_readonly("frame", [](const Frame& f) { return fromJsonText(frameReport(f.result, f.totalMs).dump()); },
                             "the frame's dict of `tumorvis render --json`")
      .def_property_readonly("width", [](const Frame& f) { return f.result.width; })
      .def_property_readonly("height", [](const Frame& f) { return f.result.height; })
      .def("save", [](const Frame& f, const std::string& path) {
        checkOutputFile(path);
        writePng({f.result.width, f.result.height, toSrgb8(f.result)}, path);
      }, py::arg("path"), "PNG, as `tumorvis render -o`");

  py::class_<Renderer, std::shared_ptr<Renderer>>(m, "Renderer",
      "Renders one volume and keeps its effect graph (normal, light, SH volumes ...) between calls: an orbit builds once.")
      .def(py::init([](VolumePtr volume, const py::kwargs& settings) {
        volume->floatImage("Renderer");
        auto r = std::make_shared<Renderer>();
        r->volume = std::move(volume);
        r->request.transferFunction = TransferFunction::load("t1-skin");
        r->request.width = r->request.height = 512;
        r->configure(settings);
        return r;
      }), py::arg("volume"))
      .def("configure", [](Renderer& r, const py::kwargs& settings) { r.configure(settings); })
      .def("render", [](Renderer& r, const py::object& progress, const py::kwargs& settings) {
        r.configure(settings);
        return std::make_shared<Frame>(withProgress(progress, [&](ProgressReporter& p) { return r.render(p); }));
      }, py::kw_only(), py::arg("progress") = py::none())
      .def_property_readonly("counters", [](const Renderer& r) { return countersOf(*r.graph); }, "builds per structure so far")
      .def_property_readonly("knobs", [](const Renderer& r) { return knobsOfRequest(r.request, r.request.model); });

  py::class_<IlluminationLab, std::shared_ptr<IlluminationLab>>(m, "IlluminationLab",
      "The IlluminationLab module's logic: one volume, the models side by side under one camera and light.")
      .def(py::init([](const Volume& volume) {
        auto lab = std::make_shared<IlluminationLab>();
        lab->load(volume.floatImage("IlluminationLab"));
        return lab;
      }), py::arg("volume"))
      .def_static("open", [](const std::string& path, const py::object& progress) {
        auto lab = std::make_shared<IlluminationLab>();
        ImageF v = withProgress(progress, [&](ProgressReporter& p) { return IlluminationLab::readVolume(path, p); });
        lab->load(std::move(v));
        return lab;
      }, py::arg("path"), py::arg("progress") = py::none(), "a study folder (its reference T1), a DICOM folder or a NIfTI file")
      .def_readwrite("azimuth", &IlluminationLab::azimuthDeg)
      .def_readwrite("elevation", &IlluminationLab::elevationDeg)
      .def_readwrite("light_azimuth", &IlluminationLab::lightAzimuthDeg)
      .def_readwrite("light_elevation", &IlluminationLab::lightElevationDeg)
      .def_readwrite("transfer_function", &IlluminationLab::transferFunction)
      .def("knobs", [](IlluminationLab& lab, const std::string& model) {
        const IlluminationModel mo = modelOf(model);
        return knobsOfRequest(lab.settings(mo), mo);
      }, py::arg("model"))
      .def("set_knobs", [](IlluminationLab& lab, const std::string& model, const py::object& knobs) {
        applyKnobs(lab.settings(modelOf(model)), knobText(knobs));
      }, py::arg("model"), py::arg("knobs"))
      .def("counters", [](IlluminationLab& lab, const std::string& model) { return countersOf(lab.graph(modelOf(model))); },
           py::arg("model"))
      .def("measure", [](const IlluminationLab& lab, const std::string& model, const py::object& progress) {
        const IlluminationModel mo = modelOf(model);
        const std::vector<bench::AccuracyRow> rows =
            withProgress(progress, [&](ProgressReporter& p) { return lab.measure(mo, p); });
        py::list out;
        for (const bench::AccuracyRow& r : rows) {
          py::dict d; // the rows of `tumorvis bench accuracy --json`
          d["model"] = r.model;
          d["knob"] = r.knob;
          d["value"] = r.value;
          d["time_ms"] = r.timeMs;
          d["build_ms"] = r.buildMs;
          d["memory_mb"] = r.memoryMb;
          d["rmse"] = r.rmse;
          d["psnr"] = r.psnr;
          out.append(d);
        }
        return out;
      }, py::arg("model"), py::kw_only(), py::arg("progress") = py::none(),
         "the accuracy bench of one model at a small size: each knob setting's time, build, memory and error")
      .def("render", [](IlluminationLab& lab, const std::string& model, const py::object& size, const py::object& progress) {
        const IlluminationModel mo = modelOf(model);
        const auto [w, h] = sizeOf(size);
        return std::make_shared<Frame>(withProgress(progress, [&](ProgressReporter& p) {
          const auto start = std::chrono::steady_clock::now();
          Frame f{lab.render(mo, w, h, p), 0};
          f.totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
          return f;
        }));
      }, py::arg("model"), py::arg("size") = py::make_tuple(256, 256), py::kw_only(), py::arg("progress") = py::none());
}

} // namespace tv::python
