#pragma once
/// The quality knobs of each illumination model by name, for the CLI (`--set NAME=VALUE`),
/// the accuracy bench and the GUI: one table, so a knob means the same everywhere.
#include "Rendering/RenderRequest.h"

#include <string>
#include <vector>

namespace tv {

struct ModelKnob {
  IlluminationModel model;  ///< None: shared by every ray-cast model (step, termination)
  const char* name;
  const char* meaning;
  double (*get)(const RenderRequest&);
  void (*set)(RenderRequest&, double);
  double lo, hi;            ///< accepted range
  bool integral;            ///< a count (slices, samples, bins): whole numbers only
};

const std::vector<ModelKnob>& modelKnobs();
/// The knobs a model responds to (its own, plus the ray-cast ones when it ray casts).
std::vector<const ModelKnob*> knobsOf(IlluminationModel model);
/// Applies "name=value[,name=value...]" for `model`; throws InputError naming a knob it does
/// not have or a value out of range.
void applyKnobs(RenderRequest& request, const std::string& assignments);

} // namespace tv
