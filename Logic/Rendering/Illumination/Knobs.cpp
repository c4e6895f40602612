#include "Rendering/Illumination/Knobs.h"

#include "Core/Error.h"
#include "Rendering/Illumination/Models.h"

#include <cmath>
#include <sstream>

namespace tv {

const std::vector<ModelKnob>& rayCastKnobs() {
  static const std::vector<ModelKnob> all = {
      TV_KNOB("step_mm", "ray-casting step (mm)", rayCast.stepMm, 1e-3, 100),
      TV_KNOB("early_termination", "opacity at which a ray stops", rayCast.earlyTerminationOpacity, 0.01, 1),
  };
  return all;
}

const KnobSweep& stepSweep() {
  static const KnobSweep sweep{"step_mm", {2.0, 1.0, 0.5, 0.25, 0.125}};
  return sweep;
}

const KnobSweep& terminationSweep() {
  static const KnobSweep sweep{"early_termination", {0.8, 0.9, 0.95, 0.99, 0.999}};
  return sweep;
}

std::vector<const ModelKnob*> knobsOf(IlluminationModel model) {
  std::vector<const ModelKnob*> out;
  const ModelDescriptor& m = modelInfo(model);
  if (!m.slicing)
    for (const ModelKnob& k : rayCastKnobs()) out.push_back(&k);
  for (const ModelKnob& k : m.knobs) out.push_back(&k);
  return out;
}

void applyKnobs(RenderRequest& r, const std::string& assignments) {
  std::istringstream list(assignments);
  std::string item;
  while (std::getline(list, item, ',')) {
    const std::size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const ModelKnob* knob = nullptr;
    for (const ModelKnob* k : knobsOf(r.model))
      if (name == k->name) knob = k;
    if (!knob) {
      std::string names;
      for (const ModelKnob* k : knobsOf(r.model)) names += (names.empty() ? "" : ", ") + std::string(k->name);
      throw InputError(name, std::string("not a knob of ") + modelInfo(r.model).name + " (" + names + ")");
    }
    double value = 0;
    try {
      std::size_t used = 0;
      value = eq == std::string::npos ? NAN : std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) value = NAN;
    } catch (const std::exception&) {
      value = NAN;
    }
    if (knob->integral && value != std::floor(value)) value = NAN;
    if (!(value >= knob->lo && value <= knob->hi))
      throw InputError(name, "needs a number in " + std::to_string(knob->lo) + " .. " + std::to_string(knob->hi));
    knob->set(r, value);
  }
}

} // namespace tv
