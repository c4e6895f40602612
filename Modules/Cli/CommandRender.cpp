// tumorvis render: CPU volume rendering. `tumorvis render --help` lists the options (declared below).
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
#include "Rendering/Illumination/ShMaterials/LightProbe.h"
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

struct RenderOptions {
  std::string volume, output, tf = "t1-brain", model = "phong";
  std::optional<std::string> knobs, brainMask, probe;
  std::optional<ViewingTask> task;
  double stepMm = RenderRequest{}.rayCast.stepMm;
  double earlyTermination = RenderRequest{}.rayCast.earlyTerminationOpacity;
  ImageSize size{512, 512};
  std::pair<double, double> view{0.0, 0.0};
  std::optional<std::pair<double, double>> light;
  double zoom = 1.0;
  int orbit = 1;
  std::optional<int> threads;
  bool ssao = false, depthDarkening = false, contours = false, last = false, noSkipping = false, json = false;
};

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void declare(CLI::App& command, RenderOptions& o) {
  addText(command, "--volume", "V", o.volume, "a NIfTI file or a DICOM series folder")->required();
  addText(command, "-o", "OUT.png", o.output, "the image (with --orbit: OUT-000.png ...)")->required();
  addText(command, "--tf", "FILE|PRESET", o.tf,
          "a transfer function JSON file {\"color\": [[x, r, g, b], ...], \"opacity\": [[x, a], ...]} or a preset (" +
              joined(TransferFunction::presetNames()) + ")");
  addChoice(command, "--model", "MODEL", o.model, illuminationModelNames(true), "the illumination model");
  addText(command, "--set", "KNOB=V[,KNOB=V...]", o.knobs,
          "the model's quality knobs by name (an unknown knob exits 2 listing the model's knobs)");
  addText(command, "--probe", "FILE", o.probe,
          "sh-materials: light with a lat-long environment map (2:1 .png, sRGB, or Radiance .hdr, linear; or sky, studio)");
  addChoice(command, "--task", "TASK", o.task,
            std::vector<std::pair<std::string, ViewingTask>>{{"relative-depth", ViewingTask::RelativeDepth},
                                                             {"absolute-depth", ViewingTask::AbsoluteDepth},
                                                             {"relative-size", ViewingTask::RelativeSize}},
            "the viewing task --model auto decides on");
  // The same ranges as the step_mm and early_termination knobs of --set.
  addNumber(command, "--step", "MM", o.stepMm, 1e-3, 100, "ray step in mm (opacity is per mm, corrected for the step)");
  addSize(command, "--size", o.size, 1, kMaxRenderSide, false, "image size in pixels (and within the memory available now)");
  addPair(command, "--view", "AZ,EL", o.view, -360, 360, "camera azimuth and elevation in degrees about the volume centre (0,0 looks at the face)");
  addNumber(command, "--zoom", "Z", o.zoom, 1e-3, 1e3, "zoom factor");
  addPair(command, "--light", "AZ,EL", o.light, -360, 360, "light direction relative to the camera in degrees (default 0,0: a headlight)");
  addFlag(command, "--ssao", o.ssao, "screen-space ambient occlusion");
  addFlag(command, "--depth-darkening", o.depthDarkening, "depth darkening");
  addFlag(command, "--contours", o.contours, "contours");
  addInteger(command, "--orbit", "N", o.orbit, 1, 3600, "N frames, azimuth stepping 360/N");
  addFlag(command, "--last", o.last, "with --orbit: write only the last frame, as OUT.png");
  addInteger(command, "--threads", "N", o.threads, 1, 1024, "worker threads (default: all cores)");
  addNumber(command, "--early-termination", "A", o.earlyTermination, 0.01, 1, "stop a ray at this opacity");
  addFlag(command, "--no-skipping", o.noSkipping, "no empty-space skipping");
  addText(command, "--brain-mask", "MASK.nii.gz", o.brainMask, "draw only the brain: voxels outside the mask take the volume's minimum");
  addFlag(command, "--json", o.json, "JSON on stdout: every frame's times, passes, samples, built structures, model, notes");
}

int run(const RenderOptions& o) {
  const std::string& output = o.output;
  checkOutputFile(output);
  // Every option is checked before the volume is loaded: a typo costs no loading time.
  RenderRequest request;
  request.transferFunction = TransferFunction::load(o.tf);
  const std::string& model = o.model;
  const auto chosen = modelByName(model);
  if (!chosen) throw InputError(model, "unknown model (" + modelNames() + ")");
  request.model = *chosen;
  request.rayCast.stepMm = o.stepMm;
  request.rayCast.earlyTerminationOpacity = o.earlyTermination;
  request.rayCast.emptySpaceSkipping = !o.noSkipping;
  if (auto knobs = o.knobs) applyKnobs(request, *knobs);
  if (o.task) request.task = *o.task;
  if (auto probe = o.probe) {
    if (request.model != IlluminationModel::ShMaterials) throw InputError("--probe", "only --model sh-materials is lit by a light probe");
    LightProbe::load(*probe); // a bad file exits before the volume loads
    request.shMaterials.probePath = *probe;
  }
  const ImageSize size = o.size;
  request.width = size.width;
  request.height = size.height;
  auto [azimuth, elevation] = o.view;
  if (auto light = o.light) {
    const auto [la, le] = *light;
    request.lights = {RenderLight{la, le, glm::dvec3(1.0), 1.0}};
  }
  if (o.threads) request.threads = *o.threads;
  request.screenSpace.ssao = o.ssao;
  request.screenSpace.depthDarkening = o.depthDarkening;
  request.screenSpace.contours = o.contours;
  const double zoom = o.zoom;
  const int frames = o.orbit;
  checkAllocation("--size " + std::to_string(size.width) + "x" + std::to_string(size.height),
                  {std::size_t(size.width), std::size_t(size.height), 1}, kRenderBytesPerPixel);
  TerminalProgress progress;
  ImageF volume = loadVolume(describeVolumes(o.volume, progress), "", progress);
  // --brain-mask: only the brain is drawn (the context outside the mask takes the minimum),
  // so a T1 preset shows the brain surface instead of the scalp.
  if (auto mask = o.brainMask) {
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
      if (frames == 1 || !o.last || f == frames - 1) {
        const std::string path = frames == 1 || o.last ? output : framePath(output, f);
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
  if (o.json) std::cout << report.dump(2) << std::endl;
  return 0;
}

} // namespace

std::vector<std::string> illuminationModelNames(bool withAuto) {
  std::vector<std::string> names;
  for (const ModelInfo& m : illuminationModels())
    if (withAuto || !m.resolve) names.push_back(m.name); // resolve: a model standing for another (auto)
  return names;
}

void addRenderCommand(CommandTable& table) {
  table.add(table.top(), "render", "CPU volume rendering of a NIfTI file or DICOM series with an illumination model", declare,
            run);
}

} // namespace tv::cli
