#include "IlluminationLabPlugin.h"

#include "IlluminationLabPanel.h"

namespace tv {

ModuleWidget* IlluminationLabPlugin::create(QWidget* parent) { return new IlluminationLabPanel(parent); }

} // namespace tv
