#pragma once
/// The quality knobs of the illumination models by name, for the CLI (`--set NAME=VALUE`),
/// the accuracy bench and the GUI. Each model declares its own in its descriptor
/// (ModelDescriptor::knobs, with TV_KNOB); the ray-cast ones are shared here, so a knob means
/// the same everywhere.
#include "Rendering/RenderRequest.h"

#include <string>
#include <type_traits>
#include <vector>

namespace tv {

struct ModelKnob {
  const char* name;
  const char* meaning;
  double (*get)(const RenderRequest&);
  void (*set)(RenderRequest&, double);
  double lo, hi;            ///< accepted range
  bool integral;            ///< a count (slices, samples, bins): whole numbers only
};

/// A knob on a RenderRequest field: TV_KNOB("slices", "slices across the volume", halfAngle.slices, 8, 8192).
#define TV_KNOB(NAME, MEANING, FIELD, LO, HI)                                                          \
  ::tv::ModelKnob {                                                                                    \
    NAME, MEANING, [](const ::tv::RenderRequest& r) { return double(r.FIELD); },                       \
        [](::tv::RenderRequest& r, double v) { r.FIELD = decltype(r.FIELD)(v); }, LO, HI,              \
        std::is_integral<std::decay_t<decltype(::tv::RenderRequest{}.FIELD)>>::value                   \
  }

/// The knobs of every ray-cast model (step, early termination).
const std::vector<ModelKnob>& rayCastKnobs();
/// The knobs a model responds to (its own, plus the ray-cast ones when it ray casts).
std::vector<const ModelKnob*> knobsOf(IlluminationModel model);
/// Applies "name=value[,name=value...]" for `model`; throws InputError naming a knob it does
/// not have or a value out of range.
void applyKnobs(RenderRequest& request, const std::string& assignments);

} // namespace tv
