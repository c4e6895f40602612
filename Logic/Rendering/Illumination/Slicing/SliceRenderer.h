#pragma once
/// Slice-based compositing shared by half angle slicing, directional occlusion and
/// multidirectional occlusion (thesis 3.2-3.4). The volume's box is cut by planes
/// p . sliceNormal = d, processed from the side that faces the light. Per slice:
///   1. every pixel ray samples the volume where it crosses the slice and composites into
///      the view buffer (front to back when the viewer faces the same side as the light,
///      back to front otherwise), lit by the light buffer;
///   2. the light buffer - a grid in the plane perpendicular to the light, each texel
///      following its light ray from slice to slice - is attenuated by the slice, then
///      blurred over a disk (the cone of the previous slice each texel gathers from).
/// The per-slice ray length of each pixel (and of the light) enters the opacity correction,
/// so any angle between view, light and slices integrates the same opacity per mm. Each
/// pixel and texel depends only on the previous slice: the image is the same for any thread
/// count, and the two per-slice loops are the shape a GPU backend draws as two passes. (On
/// the CPU the view pass runs once per batch of slices, over the light kept for each slice:
/// the same samples in the same order per pixel, with the pixel state read once per batch.)
/// Work is skipped only where it changes nothing: slices outside the range of bricks that may
/// be visible, pixels outside their first..last non-empty brick or already terminated, samples
/// (of pixels and of light texels) in cells whose voxels all classify to zero opacity (the
/// cell-occupancy bits), light texels in empty bricks (leaped) or dark (light below 1e-3 is
/// taken as none), and the blur outside the rectangle where the light differs from 1.
#include "Core/Progress.h"
#include "Rendering/RayCaster.h"

#include <string>

namespace tv {

struct SlicingPlan {
  glm::dvec3 sliceNormal{0.0, 0.0, 1.0}; ///< unit, world
  glm::dvec3 toLight{0.0, 0.0, 1.0};     ///< unit, world; toLight . sliceNormal > 0
  int slices = 256;
  int bufferSize = 256;      ///< light-buffer texels along its longer side
  double coneAngleDeg = 0;   ///< blur per slice: the cone of light each texel gathers
  double coneLengthMm = 16;  ///< OcclusionSettings::coneLengthMm
  int coneSamples = 1;
  bool phong = true;         ///< Blinn-Phong scaled by the buffer; else colour times buffer
};

/// Planar basis (u, v) perpendicular to a unit vector.
void perpendicularBasis(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v);

/// Points of a unit disk, evenly spread (Vogel's sunflower spiral), the first at the centre.
std::vector<glm::dvec2> diskPattern(int count);

/// The plan of the occlusion models: colour times the blurred occlusion buffer.
SlicingPlan occlusionPlan(const OcclusionSettings& settings, const glm::dvec3& sliceNormal, const glm::dvec3& toLight);

/// Throws Cancelled when `progress` asks to stop. `workingBytes` gets the per-frame buffers.
void renderSlices(const RenderRequest& request, const RayCastInputs& inputs, const SlicingPlan& plan, RenderResult& result,
                  ProgressReporter& progress = silentProgress());

} // namespace tv
