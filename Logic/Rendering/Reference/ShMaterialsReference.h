#pragma once
/// The brute-force reference of sh-materials (issue 21): equation 5.1 in its "shadows only"
/// configuration, integrated by Monte Carlo at every view-ray sample x:
///   L(x, wo) = TF colour * albedo * integral over the sphere of M(x, wi, wo) T(x, wi) Li(wi) dwi
///   Li  the request's probe (ShMaterialsSettings: the disk light with Blinn-Phong's ambient as
///       a uniform environment, sky, studio or a .png/.hdr file), turned by probe_rotation_deg,
///       read from its lat-long pixels (ProbeImage::at), never from its SH projection; the
///       disk as its exact radiance: a hard cap of light_radius_deg;
///   T   transmittance through the TF opacity from x along wi over ray_length_mm
///       (ReferenceKernel::transmittance: from x itself outward, ending at the box);
///   M   the material of x's scalar (the TF's "materials"; white Lambert without), its lobe
///       evaluated directly (lobeOf), not projected, about its axis: the normal (minus the
///       opacity gradient; the viewer where there is none), the view's mirror, or the view ray.
/// The model instead multiplies the SH integrals of M Li and of Lmi Li / the probe's power
/// (eq. 5.6, ShMaterialsShading.h): exact for an unoccluded point, an approximation otherwise;
/// the truth RMSE measures it, with the SH truncation and the coarse grid.
/// Directions: N = ReferenceSettings::directions uniform over the sphere (a rank-1 lattice
/// shifted per sample by its random numbers, as ReferenceKernel::capMean: each direction
/// uniform, the mean unbiased); for the disk probe N more over the disk's cap, where all of
/// its light is. A direction where M Li is 0 casts no ray.
/// Not in the reference: colour bleeding and scattering. With the model's bleeding or
/// scattering knobs on, its truth RMSE includes what they add.
#include "Rendering/Reference/LightDefinition.h"
#include "Rendering/RenderRequest.h"

namespace tv::reference {

/// What the sh-materials descriptor returns as its `reference`: the per-sample shading above,
/// keyed by the probe, its rotation and radius, the ray length and the materials.
LightDefinition shMaterialsReference(const RenderRequest& request);

} // namespace tv::reference
