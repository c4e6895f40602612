#pragma once
/// Settings of the sh-materials model (thesis chapter 5): plain data, held by RenderRequest.
#include <string>

namespace tv {

/// Equation 5.1 with SH for each factor: the environmental term Lmi per coarse-grid point
/// (visibility, optionally with colour bleeding and scattering), the material functions M
/// of the TF's "materials", and a light probe Li.
struct ShMaterialsSettings {
  int bands = 4;                  ///< 1..4: SH bands of Lmi (luminance) and of M and Li
  int chromaBands = 2;            ///< 1..bands: bands of the two chroma volumes when bleeding (5.5)
  int samples = 64;               ///< rays per coarse-grid point projecting Lmi
  double resolutionScale = 0.33;  ///< coarse-grid points per volume voxel along each axis (Table 5.1: 33 %)
  double rayLengthMm = 40;        ///< how far the Lmi rays look
  bool scattering = false;        ///< the dipole scattering pass (5.4.2) and the phase function's redistribution
  bool bleeding = false;          ///< colour bleeding (5.4.1): three coefficient volumes instead of one
  int materialSamples = 1250;     ///< directions projecting each material function (5.4.3)
  double scatteringRadiusMm = 0;  ///< the neighbourhood N(x) of 5.5; 0: 5 % of the largest box extent (|N| = 10 %)
  /// 0: the first light as a disk of `lightRadiusDeg`, with Blinn-Phong's ambient as a
  /// uniform environment; 1: "sky", 2: "studio" (Resources/LightProbes/NAME.png).
  int probe = 0;
  std::string probePath; ///< a lat-long PNG; when set it replaces `probe`
  double probeRotationDeg = 0;    ///< the probe turned about the patient's superior axis: rebuilds nothing
  double lightRadiusDeg = 20;
};

} // namespace tv
