#pragma once
/// The TumorComparison module plugin: creates the panel, nothing else.
#include "ModuleInterface.h"

#include <QObject>

namespace tv {

class TumorComparisonPlugin : public QObject, public ModuleInterface {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TumorvisModuleInterface_iid)
  Q_INTERFACES(tv::ModuleInterface)
public:
  QString id() const override { return "TumorComparison"; }
  QString title() const override { return "Tumor comparison"; }
  ModuleWidget* create(QWidget* parent) override;
};

} // namespace tv
