// Tumorvis against VTK 9.1's vtkFixedPointVolumeRayCastMapper (CPU, 2 threads) on the
// sample T1 (Colin27): same transfer function, 512x512, sample distance 0.5 mm, same views,
// three cases: the opaque t1-skin unshaded and shaded, and shaded with a semi-transparent TF
// (t1-skin's colours, opacity a ramp from 0 at 30 % of the range to 0.6 at its top, where early
// termination helps less). Reports the median frame time of each, the median ratio of frames
// rendered back to back (one of ours, one of VTK's), and each renderer's RMSE against its
// own converged reference (sample distance 0.05 mm).
// Run under a display: xvfb-run -a build/Testing/Benchmarks/tv_vtk_peer_benchmark [--case=NAME] [--threads=N] [DUMP_DIR]
// (NAME: unshaded, shaded or semi; all three without. N: threads of both renderers, 2 by default). With DUMP_DIR, each view's images and their error against the reference (|difference|
// times 16) are written there as PNG, to see where each renderer's error lies.
#include "IO/NiftiIO.h"
#include "IO/PngIO.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/VolumeRenderer.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace tv;

namespace {

constexpr int kSize = 512;
constexpr int kRepeats = 7; ///< frames per view and renderer

/// The same voxels on an identity-direction grid (VTK's fixed-point mapper ignores
/// direction matrices): axes with negative direction are flipped, so world points match.
vtkNew<vtkImageData> toVtk(const ImageF& image) {
  const Geometry& g = image.geometry;
  vtkNew<vtkImageData> data;
  data->SetDimensions(int(g.size[0]), int(g.size[1]), int(g.size[2]));
  data->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
  bool flip[3];
  double origin[3];
  for (int a = 0; a < 3; ++a) {
    flip[a] = g.direction[a][a] < 0;
    const double end = g.origin[a] + g.direction[a][a] * g.spacing[a] * double(g.size[std::size_t(a)] - 1);
    origin[a] = flip[a] ? end : g.origin[a];
  }
  data->SetOrigin(origin);
  data->AllocateScalars(VTK_FLOAT, 1);
  auto* out = static_cast<float*>(data->GetScalarPointer());
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) {
        const std::size_t si = flip[0] ? g.size[0] - 1 - i : i, sj = flip[1] ? g.size[1] - 1 - j : j,
                          sk = flip[2] ? g.size[2] - 1 - k : k;
        out[i + g.size[0] * (j + g.size[1] * k)] = image.at(si, sj, sk);
      }
  return data;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double rmse(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double s = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    const glm::vec3 d = a[n] - b[n];
    s += double(glm::dot(d, d));
  }
  return std::sqrt(s / (3.0 * double(a.size())));
}

struct VtkScene {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkLight> light;

  VtkScene(vtkImageData* data, const TransferFunction& tf, bool shaded, const BlinnPhongSettings& phong, int threads) {
    vtkNew<vtkColorTransferFunction> color;
    for (const auto& p : tf.color) color->AddRGBPoint(p.x, p.rgb.r, p.rgb.g, p.rgb.b);
    vtkNew<vtkPiecewiseFunction> opacity;
    for (const auto& p : tf.opacity) opacity->AddPoint(p.x, p.alpha);
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(1.0);
    property->SetInterpolationTypeToLinear();
    property->SetShade(shaded);
    property->SetAmbient(phong.ambient);
    property->SetDiffuse(phong.diffuse);
    property->SetSpecular(phong.specular);
    property->SetSpecularPower(phong.shininess);
    mapper->SetInputData(data);
    mapper->SetNumberOfThreads(threads);
    mapper->SetAutoAdjustSampleDistances(0);
    mapper->SetLockSampleDistanceToInputSpacing(0);
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    renderer->SetBackground(0, 0, 0);
    // The headlight VTK would create has ambient colour 0, and its fixed-point mapper scales
    // the material's ambient coefficient by the light's ambient colour: without this, VTK's
    // images lack the ambient term ours have (a third darker, so smaller errors in absolute
    // terms). With it, both renderers evaluate the same Blinn-Phong formula.
    light->SetLightTypeToHeadlight();
    light->SetAmbientColor(1, 1, 1);
    light->SetDiffuseColor(1, 1, 1);
    light->SetSpecularColor(1, 1, 1);
    light->SetIntensity(1);
    renderer->AddLight(light);
    window->SetOffScreenRendering(1);
    window->AddRenderer(renderer);
    window->SetSize(kSize, kSize);
  }

  std::vector<glm::vec3> render(const Camera& c, double sampleDistance, double& ms) {
    mapper->SetSampleDistance(sampleDistance);
    mapper->SetInteractiveSampleDistance(sampleDistance);
    mapper->SetImageSampleDistance(1.0);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(c.eye.x, c.eye.y, c.eye.z);
    camera->SetFocalPoint(c.target.x, c.target.y, c.target.z);
    camera->SetViewUp(c.up.x, c.up.y, c.up.z);
    camera->SetViewAngle(c.verticalFieldOfViewDeg);
    renderer->ResetCameraClippingRange();
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    vtkNew<vtkUnsignedCharArray> array;
    window->GetPixelData(0, 0, kSize - 1, kSize - 1, 1, array);
    const unsigned char* pixels = array->GetPointer(0);
    std::vector<glm::vec3> out(std::size_t(kSize * kSize));
    for (int y = 0; y < kSize; ++y) // VTK rows bottom-up
      for (int x = 0; x < kSize; ++x) {
        const std::size_t n = (std::size_t(kSize - 1 - y) * kSize + std::size_t(x)) * 3;
        out[std::size_t(y) * kSize + std::size_t(x)] = glm::vec3(pixels[n], pixels[n + 1], pixels[n + 2]) / 255.f;
      }
    return out;
  }
};

std::vector<glm::vec3> ours(RenderRequest r, double step, EffectGraph& graph, double& ms) {
  r.rayCast.stepMm = step;
  const auto start = std::chrono::steady_clock::now();
  const RenderResult result = renderVolume(r, graph);
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // Compare like VTK: 8-bit display values without sRGB encoding.
  std::vector<glm::vec3> out(result.color.size());
  for (std::size_t n = 0; n < out.size(); ++n)
    out[n] = glm::round(glm::clamp(glm::vec3(result.color[n]), 0.f, 1.f) * 255.f) / 255.f;
  return out;
}

/// Writes `image`, or with `reference` the amplified error |image - reference| x 16.
void dump(const std::string& path, const std::vector<glm::vec3>& image, const std::vector<glm::vec3>* reference = nullptr) {
  RgbImage out{kSize, kSize, std::vector<std::uint8_t>(image.size() * 3)};
  for (std::size_t n = 0; n < image.size(); ++n) {
    const glm::vec3 v = reference ? glm::abs(image[n] - (*reference)[n]) * 16.f : image[n];
    for (int c = 0; c < 3; ++c) out.rgb[n * 3 + std::size_t(c)] = std::uint8_t(std::lround(std::clamp(v[c], 0.f, 1.f) * 255.f));
  }
  writePng(out, path);
}

} // namespace

int main(int argc, char** argv) {
  std::string dumpDir, only;
  int threads = 2;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg.rfind("--case=", 0) == 0) only = arg.substr(7);
    else if (arg.rfind("--threads=", 0) == 0) threads = std::max(1, std::atoi(arg.c_str() + 10));
    else dumpDir = arg;
  }
  // VTK 9.1's OpenGL here has only the X window (no EGL/OSMesa build): without a display it
  // logs "bad X server connection" and aborts. Say so in one line and exit instead.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "tv_vtk_peer_benchmark: VTK's renderer needs an X display (none in DISPLAY); run it under xvfb-run -a\n");
    return 2;
  }
  const ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
  const TransferFunction skin = TransferFunction::load("t1-skin");
  TransferFunction semi = skin;
  const auto range = std::minmax_element(t1.voxels.begin(), t1.voxels.end());
  semi.opacity = {{*range.first, 0.0}, {*range.first + 0.3 * (*range.second - *range.first), 0.0}, {*range.second, 0.6}};
  struct Case {
    const char* name;
    bool shaded;
    const TransferFunction& tf;
  };
  const Case cases[] = {{"unshaded", false, skin}, {"shaded", true, skin}, {"semi", true, semi}};
  const Geometry& g = t1.geometry;
  const std::vector<std::pair<double, double>> views = {{0, 0}, {60, 15}, {150, -10}, {240, 30}};
  vtkNew<vtkImageData> data;
  data->DeepCopy(toVtk(t1));
  std::printf("%-9s %6s %12s %12s %8s %12s %12s\n", "shading", "view", "tumorvis ms", "vtk ms", "ratio", "tv rmse", "vtk rmse");
  for (const Case& c : cases) {
    if (!only.empty() && only != c.name) continue;
    const bool shaded = c.shaded;
    const TransferFunction& tf = c.tf;
    RenderRequest request;
    request.volume = &t1;
    request.transferFunction = tf;
    request.model = shaded ? IlluminationModel::Phong : IlluminationModel::None;
    request.width = request.height = kSize;
    request.threads = threads;
    request.rayCast.earlyTerminationOpacity = 0.99;
    VtkScene vtk(data, tf, shaded, request.phong, threads);
    EffectGraph graph;
    std::vector<double> ourTimes, vtkTimes, ratios;
    for (std::size_t v = 0; v < views.size(); ++v) {
      request.camera = framingCamera(g, views[v].first, views[v].second);
      double ms = 0, vms = 0, ignore = 0;
      if (v == 0) ours(request, 0.5, graph, ignore); // builds the cached structures once
      const auto referenceOurs = ours(request, 0.05, graph, ignore);
      const auto referenceVtk = vtk.render(request.camera, 0.05, ignore);
      std::vector<double> t, vt, pairRatios;
      std::vector<glm::vec3> imageOurs, imageVtk;
      // Frames alternate between the two renderers, so a change in the machine's load hits
      // both; each pair gives a ratio, and the medians are reported.
      for (int repeat = 0; repeat < kRepeats; ++repeat) {
        imageOurs = ours(request, 0.5, graph, ms);
        imageVtk = vtk.render(request.camera, 0.5, vms);
        t.push_back(ms);
        vt.push_back(vms);
        pairRatios.push_back(ms / vms);
        ratios.push_back(ms / vms);
      }
      if (!dumpDir.empty()) {
        const std::string stem = dumpDir + "/" + c.name + "-view" + std::to_string(v);
        dump(stem + "-tumorvis.png", imageOurs);
        dump(stem + "-vtk.png", imageVtk);
        dump(stem + "-tumorvis-error.png", imageOurs, &referenceOurs);
        dump(stem + "-vtk-error.png", imageVtk, &referenceVtk);
      }
      ourTimes.push_back(median(t));
      vtkTimes.push_back(median(vt));
      std::printf("%-9s %6zu %12.1f %12.1f %8.3f %12.3e %12.3e\n", c.name, v, median(t), median(vt),
                  median(pairRatios), rmse(imageOurs, referenceOurs), rmse(imageVtk, referenceVtk));
    }
    std::printf("%-9s median frame: tumorvis %.1f ms, vtk %.1f ms; median ratio of the %zu frame pairs %.3f\n",
                c.name, median(ourTimes), median(vtkTimes), ratios.size(), median(ratios));
  }
  return 0;
}
