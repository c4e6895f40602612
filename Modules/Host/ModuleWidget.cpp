// The moc output of ModuleWidget (its signals), in the library host and plugins share.
#include "ModuleInterface.h"
