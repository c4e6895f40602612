#pragma once
/// What a 2D view writes around its image: the orientation letters at the four edges, the
/// plane's position and slice number, and a scale bar. The content is computed here once for
/// every view; the drawing is per medium: drawSliceAnnotation burns it into the headless PNGs
/// (`tumorvis slice`, `tumorvis compare`) with the built-in bitmap font, the workstation's
/// SliceView draws the same strings with QPainter so they stay sharp at any widget size.
#include "IO/PngIO.h"
#include "Slicing/PatientSlicer.h"

#include <string>

namespace tv {

struct SliceAnnotation {
  char left = 'R', right = 'L', top = 'A', bottom = 'P'; ///< the patient direction each edge faces
  std::string position;  ///< e.g. "S 12.5 MM": the plane's LPS coordinate, named by its direction
  std::string slice;     ///< e.g. "73/181": slice number (1-based) of the count
  double scaleBarMm = 10;
  double scaleBarPixels = 10; ///< in image pixels
};

/// The letter (R L A P S I) of the patient direction closest to an LPS vector.
char patientDirectionLetter(const glm::dvec3& lps);
SliceAnnotation annotateSlice(const PatientSliceGrid& grid);
/// Letters at the edge midpoints, position and slice top-left (under the top letter's row),
/// scale bar bottom-left; glyphs
/// grow with the image (1 pixel per font pixel up to 300 pixels, then more).
void drawSliceAnnotation(RgbImage& image, const SliceAnnotation& annotation);

} // namespace tv
