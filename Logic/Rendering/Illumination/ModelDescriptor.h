#pragma once
/// One illumination model, declared in its own folder (Illumination/<Model>/Descriptor.cpp)
/// and listed once in Models.h (TV_ILLUMINATION_MODELS). Everything that differs between
/// models lives here: the renderer, the CLI, the lab and the accuracy bench read it and
/// never compare model ids.
#include "Core/Progress.h"
#include "Rendering/Illumination/Knobs.h"
#include "Rendering/Reference/LightDefinition.h"
#include "Rendering/RenderRequest.h"

#include <string>
#include <vector>

namespace tv {

class EffectGraph;
struct RayCastInputs;
struct RenderResult;
struct SlicingPlan;

/// A knob swept by the accuracy bench: each value moves alone from the converged settings.
struct KnobSweep {
  const char* name; ///< one of the model's knobs (ModelDescriptor::knobs or the ray-cast ones)
  std::vector<double> values;
  /// For knobs of the lighting, not the sampling: reference and sweep both use this step
  /// (0 = the converged reference step), so the row isolates the knob at a bearable cost.
  double stepMm = 0;
};

struct ModelDescriptor {
  ModelDescriptor(IlluminationModel id, const char* modelName) : model(id), name(modelName) {}
  IlluminationModel model; ///< the id a RenderRequest carries
  const char* name;        ///< CLI, bench, GUI and saved settings: never changes once released
  bool needsLight = false;        ///< rendering without a light is an input error
  /// The light belongs to the scene: callers place it once (from a reference view) and an
  /// orbit moves the camera, not the light. Else the light is given relative to the camera.
  bool lightFixedInWorld = false;
  bool slicing = false;    ///< rendered by the slice renderer (slicePlan) instead of the ray caster
  bool gradients = false;  ///< needs opacity gradients (the slices' Blinn-Phong, or SH's and AO's lookup along the normal)
  bool normals = false;    ///< ray-cast Blinn-Phong: per-voxel normals shaded through a per-frame table
  /// The model's own knobs; a ray-cast model also answers to rayCastKnobs().
  std::vector<ModelKnob> knobs;
  /// The bench's sweep (empty: the model is not benched) and the settings at which the
  /// model is converged (the bench's reference).
  std::vector<KnobSweep> sweep;
  void (*converge)(RenderRequest&) = [](RenderRequest&) {};
  /// What the model builds in the effect graph beyond the shared table, gradients, normals
  /// and bricks (null: nothing); sets its fields of `inputs`.
  void (*prepare)(const RenderRequest&, EffectGraph&, RayCastInputs& inputs, std::vector<std::string>& built) = nullptr;
  /// Slice-based models: the frame's slice plan (`note` for the result's notes).
  SlicingPlan (*slicePlan)(const RenderRequest&, std::string* note) = nullptr;
  /// Ray-cast models: the ray loop instantiated with the model's shading policy
  /// (castRaysWith<Policy>, RayCaster.h), chosen per frame by the model.
  void (*castRays)(const RenderRequest&, const RayCastInputs&, RenderResult&, ProgressReporter&) = nullptr;
  /// Models that stand for another (Auto): the request to render instead and why (null:
  /// renders itself).
  RenderRequest (*resolve)(const RenderRequest&, EffectGraph&, std::vector<std::string>& built, std::string& reason) = nullptr;
  /// What the model approximates, for the brute-force reference (Rendering/Reference) and
  /// `bench accuracy --truth` (null: no reference yet; its truth column stays empty).
  reference::LightDefinition (*reference)(const RenderRequest&) = nullptr;
};

/// The bench's sweeps of the ray-cast sampling, shared by the ray-cast models.
const KnobSweep& stepSweep();
const KnobSweep& terminationSweep();

} // namespace tv
