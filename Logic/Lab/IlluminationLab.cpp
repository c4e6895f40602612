#include "Lab/IlluminationLab.h"

#include "Core/Error.h"
#include "IO/StudyManifest.h"
#include "IO/VolumeSource.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/VolumeRenderer.h"

#include <filesystem>

namespace tv {

ImageF IlluminationLab::readVolume(const std::string& path, ProgressReporter& progress) {
  if (std::filesystem::exists(std::filesystem::path(path) / "study.json")) {
    const StudyManifest study = readStudyManifest(path);
    const StudySeriesEntry& t1 = study.timePoints[0].series[SeriesT1];
    return loadVolume(describeVolumes(t1.folder, progress), t1.uid, progress);
  }
  return loadVolume(describeVolumes(path, progress), "", progress);
}

void IlluminationLab::load(ImageF volume) {
  volume_ = std::make_unique<ImageF>(std::move(volume));
  graphs_.clear();
}

RenderRequest& IlluminationLab::settings(IlluminationModel model) {
  auto it = settings_.find(model);
  if (it == settings_.end()) {
    RenderRequest r;
    r.model = model;
    it = settings_.emplace(model, r).first;
  }
  return it->second;
}

RenderRequest IlluminationLab::request(IlluminationModel model, int width, int height) const {
  if (!volume_) throw InputError("illumination lab", "no volume loaded");
  auto it = settings_.find(model);
  RenderRequest r = it != settings_.end() ? it->second : RenderRequest{};
  r.model = model;
  r.volume = volume_.get();
  r.transferFunction = editedTransferFunction ? *editedTransferFunction : TransferFunction::load(transferFunction);
  const Geometry& g = volume_->geometry;
  r.camera = framingCamera(g, azimuthDeg, elevationDeg);
  // A model whose light belongs to the scene gets it placed relative to the default view,
  // so orbiting the camera moves no light; the others keep it relative to the camera.
  r.lights = lightsFor(model, {RenderLight{lightAzimuthDeg, lightElevationDeg, glm::dvec3(1.0), 1.0}}, Camera::orbit(g.centre(), 1.0, 30, 15));
  r.width = width;
  r.height = height;
  return r;
}

EffectGraph& IlluminationLab::graph(IlluminationModel model) {
  auto& graph = graphs_[model];
  if (!graph) graph = std::make_unique<EffectGraph>();
  return *graph;
}

RenderResult IlluminationLab::render(IlluminationModel model, int width, int height, ProgressReporter& progress) {
  return renderVolume(request(model, width, height), graph(model), progress);
}

std::vector<bench::AccuracyRow> IlluminationLab::measure(IlluminationModel model, ProgressReporter& progress) const {
  if (!volume_) throw InputError("illumination lab", "no volume loaded");
  bench::AccuracySettings s;
  s.models = {modelInfo(model).name};
  progress.step(0.0, std::string("measuring ") + modelInfo(model).name);
  return bench::runAccuracyBench(*volume_, s);
}

} // namespace tv
