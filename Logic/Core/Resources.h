#pragma once
/// Where Tumorvis's presets (Resources/: transfer functions, …) are, for a build tree and an
/// installed tree alike, so an installed binary does not depend on the checkout.
#include <string>

namespace tv {

/// The first of: $TUMORVIS_RESOURCES_DIR; PREFIX/share/tumorvis/Resources when the running
/// executable is PREFIX/bin/NAME (an installed tree, `cmake --install`); the source tree's
/// Resources/ (a build tree).
std::string resourcesFolder();

} // namespace tv
