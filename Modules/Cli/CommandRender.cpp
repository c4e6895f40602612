// tumorvis render --volume V [--tf FILE|PRESET] [--model phong|none] [--step S] [--size WxH]
//   [--view AZ,EL] [--zoom Z] [--light AZ,EL] [--ssao] [--depth-darkening] [--contours]
//   [--orbit N [--last]] [--threads N] [--early-termination A] [--no-skipping] -o OUT.png [--json]
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "Core/Error.h"
#include "Core/MaskedVolume.h"
#include "Core/MemoryLimits.h"
#include "Core/PendingFile.h"
#include "IO/PngIO.h"
#include "IO/NiftiIO.h"
#include "IO/VolumeSource.h"
#include "Rendering/FrameReport.h"
#include "Rendering/FramingCamera.h"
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

/// Longest image side: 8192² pixels already need about 3 GiB of frame buffers.
constexpr int kMaxRenderSide = 8192;
/// Frame buffers per pixel: RenderResult's colour, depth and first hit (32 bytes), the
/// screen-space passes' buffers and the 8-bit copies for the PNG.
constexpr std::size_t kRenderBytesPerPixel = 48;

std::string framePath(const std::string& output, int frame) {
  const std::size_t dot = output.rfind('.');
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%03d", frame);
  return dot == std::string::npos ? output + suffix : output.substr(0, dot) + suffix + output.substr(dot);
}

} // namespace

int runRender(int argc, char** argv) {
  Arguments args(argc, argv, 2,
                 {"--volume", "--tf", "--model", "--step", "--size", "--view", "--zoom", "--light", "--orbit", "--threads",
                  "--early-termination", "--set", "--task", "--brain-mask", "-o"},
                 {"--ssao", "--depth-darkening", "--contours", "--json", "--last", "--no-skipping"});
  const auto volumePath = args.value("--volume");
  const auto output = args.value("-o");
  if (!volumePath || !output) throw UsageError{"render needs --volume V and -o OUT.png"};
  checkOutputFile(*output);
  // Every option is checked before the volume is loaded: a typo costs no loading time.
  RenderRequest request;
  request.transferFunction = TransferFunction::load(args.value("--tf").value_or("t1-brain"));
  const std::string model = args.value("--model").value_or("phong");
  const auto chosen = modelByName(model);
  if (!chosen) throw InputError(model, "unknown model (" + modelNames() + ")");
  request.model = *chosen;
  // The same ranges as the step_mm and early_termination knobs of --set.
  request.rayCast.stepMm = args.number("--step", request.rayCast.stepMm, 1e-3, 100);
  request.rayCast.earlyTerminationOpacity = args.number("--early-termination", request.rayCast.earlyTerminationOpacity, 0.01, 1);
  request.rayCast.emptySpaceSkipping = !args.flag("--no-skipping");
  if (auto knobs = args.value("--set")) applyKnobs(request, *knobs);
  if (auto task = args.value("--task")) {
    if (*task == "relative-depth") request.task = ViewingTask::RelativeDepth;
    else if (*task == "absolute-depth") request.task = ViewingTask::AbsoluteDepth;
    else if (*task == "relative-size") request.task = ViewingTask::RelativeSize;
    else throw InputError(*task, "unknown task (relative-depth, absolute-depth, relative-size)");
  }
  const ImageSize size = args.value("--size") ? parseSize(*args.value("--size"), "--size", 1, kMaxRenderSide, false) : ImageSize{512, 512};
  request.width = size.width;
  request.height = size.height;
  auto [azimuth, elevation] = args.value("--view") ? parsePair(*args.value("--view"), "--view", -360, 360) : std::pair{0.0, 0.0};
  if (auto light = args.value("--light")) {
    const auto [la, le] = parsePair(*light, "--light", -360, 360);
    request.lights = {RenderLight{la, le, glm::dvec3(1.0), 1.0}};
  }
  request.threads = int(args.integer("--threads", request.threads, 1, 1024));
  request.screenSpace.ssao = args.flag("--ssao");
  request.screenSpace.depthDarkening = args.flag("--depth-darkening");
  request.screenSpace.contours = args.flag("--contours");
  const double zoom = args.number("--zoom", 1.0, 1e-3, 1e3);
  const int frames = int(args.integer("--orbit", 1, 1, 3600));
  checkAllocation("--size " + std::to_string(size.width) + "x" + std::to_string(size.height),
                  {std::size_t(size.width), std::size_t(size.height), 1}, kRenderBytesPerPixel);
  TerminalProgress progress;
  ImageF volume = loadVolume(describeVolumes(*volumePath, progress), "", progress);
  // --brain-mask: only the brain is drawn (the context outside the mask takes the minimum),
  // so a T1 preset shows the brain surface instead of the scalp.
  if (auto mask = args.value("--brain-mask")) {
    if (!isNiftiPath(*mask)) throw InputError(*mask, "the brain mask must be a NIfTI mask (.nii, .nii.gz)");
    volume = maskedVolume(volume, readNiftiMask(*mask), *mask);
  }
  request.volume = &volume;

  // The model's light policy: a light of the scene is fixed where the first view puts it, so
  // an orbit moves the camera, not the light.
  request.lights = lightsFor(request.model, request.lights, framingCamera(volume.geometry, azimuth, elevation, zoom));
  EffectGraph graph;
  nlohmann::json report = {{"frames", nlohmann::json::array()}};
  std::vector<std::string> written; // finished frames are kept when an orbit is cancelled
  try {
    for (int f = 0; f < frames; ++f) {
      progress.step(double(f) / frames, "rendering");
      request.camera = framingCamera(volume.geometry, azimuth + 360.0 * f / frames, elevation, zoom);
      const auto start = std::chrono::steady_clock::now();
      const RenderResult result = renderVolume(request, graph, progress);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      report["frames"].push_back(frameReport(result, ms));
      if (f == 0)
        for (const std::string& note : result.notes) std::cerr << "tumorvis: " << note << "\n";
      if (frames == 1 || !args.flag("--last") || f == frames - 1) {
        const std::string path = frames == 1 || args.flag("--last") ? *output : framePath(*output, f);
        // A Ctrl-C while the file is written discards it (it is not counted as kept).
        writePng({result.width, result.height, toSrgb8(result)}, path, &progress);
        written.push_back(path);
      }
    }
  } catch (const Cancelled&) {
    if (written.empty()) throw;
    throw CancelledKeeping{"kept the " + std::to_string(written.size()) + " of " + std::to_string(frames) +
                           " frames already written (" + written.front() + (written.size() > 1 ? " .. " + written.back() : "") +
                           ")"};
  }
  // report, not step: a Ctrl-C after the last file is committed cancels nothing any more.
  progress.report(1.0, "rendering");
  if (args.flag("--json")) std::cout << report.dump(2) << std::endl;
  return 0;
}

} // namespace tv::cli
