#pragma once
/// The diverging colour map of the change closeup: Moreland's cool-warm (2009), shrinkage
/// in the cool arm, growth in the warm arm, no change the neutral grey between them; and its
/// colour bar in mm, burnt into an image (headless PNGs and the workstation's view alike).
/// By hand: VTK's vtkColorTransferFunction lives in its rendering module, which Logic does
/// not link.
#include "IO/PngIO.h"

#include <glm/glm.hpp>

#include <string>

namespace tv {

/// sRGB in 0..1 of a signed change: `t` = change / range, clamped to -1..1.
glm::vec3 divergingColour(double t);
/// A symmetric range of the colour bar that covers `maxMm`: 1, 2 or 5 times a power of ten.
double niceChangeRange(double maxMm);
/// Signed text of a number of mm: "+4.0 mm", "0 mm", "-2.5 mm".
std::string signedMmText(double mm);
/// A vertical colour bar in the image's lower right corner, -range (bottom) .. +range (top), with
/// its ends and 0 labelled in mm.
void drawChangeColourBar(RgbImage& image, double rangeMm);

} // namespace tv
