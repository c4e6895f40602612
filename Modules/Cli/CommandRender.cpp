// tumorvis render --volume V [--tf FILE|PRESET] [--model phong|none] [--step S] [--size WxH]
//   [--view AZ,EL] [--zoom Z] [--light AZ,EL] [--ssao] [--depth-darkening] [--contours]
//   [--orbit N [--last]] [--threads N] [--early-termination A] [--no-skipping] -o OUT.png [--json]
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/PngIO.h"
#include "IO/VolumeSource.h"
#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Shading/BlinnPhong.h"
#include "Rendering/VolumeRenderer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace tv::cli {

namespace {

std::string framePath(const std::string& output, int frame) {
  const std::size_t dot = output.rfind('.');
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%03d", frame);
  return dot == std::string::npos ? output + suffix : output.substr(0, dot) + suffix + output.substr(dot);
}

} // namespace

/// The camera that frames the whole volume box from (azimuth, elevation).
Camera framingCamera(const Geometry& g, double azimuth, double elevation, double zoom) {
  const glm::dvec3 center = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
  const double radius = 0.5 * glm::length(g.extent());
  const double fov = 30.0;
  return Camera::orbit(center, radius / std::sin(glm::radians(fov) * 0.5) / std::max(zoom, 1e-3), azimuth, elevation, fov);
}

int runRender(int argc, char** argv) {
  Arguments args(argc, argv, 2,
                 {"--volume", "--tf", "--model", "--step", "--size", "--view", "--zoom", "--light", "--orbit", "--threads",
                  "--early-termination", "--set", "--task", "-o"},
                 {"--ssao", "--depth-darkening", "--contours", "--json", "--last", "--no-skipping"});
  const auto volumePath = args.value("--volume");
  const auto output = args.value("-o");
  if (!volumePath || !output) throw UsageError{"render needs --volume V and -o OUT.png"};
  checkOutputFile(*output);
  TerminalProgress progress;
  const ImageF volume = loadVolume(describeVolumes(*volumePath, progress), "", progress);

  RenderRequest request;
  request.volume = &volume;
  request.transferFunction = TransferFunction::load(args.value("--tf").value_or("t1-brain"));
  const std::string model = args.value("--model").value_or("phong");
  const auto chosen = modelByName(model);
  if (!chosen) throw InputError(model, "unknown model (" + modelNames() + ")");
  request.model = *chosen;
  if (auto s = args.value("--step")) request.rayCast.stepMm = parseNumber(*s, "--step");
  if (auto e = args.value("--early-termination")) request.rayCast.earlyTerminationOpacity = parseNumber(*e, "--early-termination");
  request.rayCast.emptySpaceSkipping = !args.flag("--no-skipping");
  if (auto knobs = args.value("--set")) applyKnobs(request, *knobs);
  if (auto task = args.value("--task")) {
    if (*task == "relative-depth") request.task = ViewingTask::RelativeDepth;
    else if (*task == "absolute-depth") request.task = ViewingTask::AbsoluteDepth;
    else if (*task == "relative-size") request.task = ViewingTask::RelativeSize;
    else throw InputError(*task, "unknown task (relative-depth, absolute-depth, relative-size)");
  }
  if (auto size = args.value("--size")) {
    const std::size_t x = size->find('x');
    if (x == std::string::npos) throw UsageError{"--size takes WxH"};
    request.width = int(parseNumber(size->substr(0, x), "--size"));
    request.height = int(parseNumber(size->substr(x + 1), "--size"));
  } else {
    request.width = request.height = 512;
  }
  auto [azimuth, elevation] = args.value("--view") ? parsePair(*args.value("--view"), "--view") : std::pair{0.0, 0.0};
  if (auto light = args.value("--light")) {
    const auto [la, le] = parsePair(*light, "--light");
    request.lights = {RenderLight{la, le, glm::dvec3(1.0), 1.0}};
  }
  if (auto t = args.value("--threads")) request.threads = int(parseNumber(*t, "--threads"));
  request.screenSpace.ssao = args.flag("--ssao");
  request.screenSpace.depthDarkening = args.flag("--depth-darkening");
  request.screenSpace.contours = args.flag("--contours");
  const double zoom = args.value("--zoom") ? parseNumber(*args.value("--zoom"), "--zoom") : 1.0;
  const int frames = args.value("--orbit") ? int(parseNumber(*args.value("--orbit"), "--orbit")) : 1;
  if (frames < 1 || frames > 3600) throw UsageError{"--orbit takes 1..3600 frames"};

  if (request.model == IlluminationModel::ShadowVolume || request.model == IlluminationModel::SphericalHarmonics) {
    // A light volume belongs to the scene: fix the light where the first view puts it, so an
    // orbit moves the camera, not the light.
    const Camera first = framingCamera(volume.geometry, azimuth, elevation, zoom);
    for (RenderLight& l : request.lights) {
      l.worldToLight = glm::dvec3(worldLights({l}, first).at(0).toLight);
      l.fixedInWorld = true;
    }
  }
  EffectGraph graph;
  nlohmann::json report = {{"frames", nlohmann::json::array()}};
  for (int f = 0; f < frames; ++f) {
    progress.step(double(f) / frames, "rendering");
    request.camera = framingCamera(volume.geometry, azimuth + 360.0 * f / frames, elevation, zoom);
    const auto start = std::chrono::steady_clock::now();
    const RenderResult result = renderVolume(request, graph, progress);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    report["frames"].push_back({{"total_ms", ms}, {"passes", result.passMs}, {"samples", result.samples}, {"built", result.built},
                                {"model", result.model}, {"notes", result.notes}, {"working_bytes", result.workingBytes}});
    if (f == 0)
      for (const std::string& note : result.notes) std::cerr << "tumorvis: " << note << "\n";
    if (frames == 1 || !args.flag("--last") || f == frames - 1) {
      const std::string path = frames == 1 || args.flag("--last") ? *output : framePath(*output, f);
      writePng({result.width, result.height, toSrgb8(result)}, path);
    }
  }
  progress.step(1.0, "rendering");
  if (args.flag("--json")) std::cout << report.dump(2) << std::endl;
  return 0;
}

} // namespace tv::cli
