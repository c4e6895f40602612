#include "TumorComparisonPlugin.h"

#include "TumorComparisonPanel.h"

namespace tv {

ModuleWidget* TumorComparisonPlugin::create(QWidget* parent) { return new TumorComparisonPanel(parent); }

} // namespace tv
