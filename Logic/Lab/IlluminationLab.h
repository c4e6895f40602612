#pragma once
/// The IlluminationLab module's logic (no Qt): one volume, the illumination models side by
/// side under one camera and light, each model's quality knobs, and each knob's measured
/// time and error from the accuracy bench. Each model keeps its own effect graph, so
/// switching between them rebuilds nothing.
#include "Bench/AccuracyBench.h"
#include "Core/Image.h"
#include "Core/Progress.h"
#include "Rendering/EffectGraph.h"
#include "Rendering/RenderRequest.h"
#include "Rendering/RenderResult.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tv {

class IlluminationLab {
public:
  /// A study folder (its reference T1), a DICOM series folder or a NIfTI file.
  static ImageF readVolume(const std::string& path, ProgressReporter& progress = silentProgress());
  void load(ImageF volume);
  bool loaded() const { return volume_ != nullptr; }
  const ImageF& volume() const { return *volume_; }

  double azimuthDeg = 30, elevationDeg = 15;
  /// Relative to the default view (30, 15) for a model whose light is fixed in the world,
  /// else relative to the current camera (lightsFor, Illumination/Models.h).
  double lightAzimuthDeg = -40, lightElevationDeg = 30;
  std::string transferFunction = "t1-skin";
  /// An edited TF (the panel's editor) instead of the preset `transferFunction` names.
  std::optional<TransferFunction> editedTransferFunction;

  /// The request a model renders with (its knobs set through knobs.h names).
  RenderRequest& settings(IlluminationModel model);
  RenderRequest request(IlluminationModel model, int width, int height) const;
  /// The caches of a model's renders (one render at a time may use a graph).
  EffectGraph& graph(IlluminationModel model);
  RenderResult render(IlluminationModel model, int width, int height, ProgressReporter& progress = silentProgress());
  /// Runs the accuracy bench for one model at a small size: its knobs' time and error.
  std::vector<bench::AccuracyRow> measure(IlluminationModel model, ProgressReporter& progress = silentProgress()) const;

private:
  std::unique_ptr<ImageF> volume_;
  std::map<IlluminationModel, RenderRequest> settings_;
  std::map<IlluminationModel, std::unique_ptr<EffectGraph>> graphs_;
};

} // namespace tv
