#pragma once
/// The IlluminationLab module plugin: creates the panel, nothing else.
#include "ModuleInterface.h"

#include <QObject>

namespace tv {

class IlluminationLabPlugin : public QObject, public ModuleInterface {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID TumorvisModuleInterface_iid)
  Q_INTERFACES(tv::ModuleInterface)
public:
  QString id() const override { return "IlluminationLab"; }
  QString title() const override { return "Illumination lab"; }
  ModuleWidget* create(QWidget* parent) override;
};

} // namespace tv
