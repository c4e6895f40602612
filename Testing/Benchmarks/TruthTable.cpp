// The README's table of every occlusion model at its defaults against its brute-force
// reference (Colin27, t1-skin, the accuracy bench's 48x48 view): truth RMSE, RMSE against the
// model's converged setting, the converged setting against the truth, and the median of 5 warm
// frames. A table to read, not a check (the checks are GridLookupTruthTest and ReferenceTest).
//   build/Testing/Benchmarks/tv_truth_table
#include "IO/NiftiIO.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/Illumination/Models.h"
#include "Rendering/Reference/ReferenceRenderer.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace tv;
using namespace tv::reference;

int main() {
  std::printf("| model | truth RMSE | RMSE vs converged | converged vs truth | frame ms | reference |\n|---|---|---|---|---|---|\n");
  const ImageF volume = readNiftiFloat(TUMORVIS_CH2_PATH);
  ReferenceSettings s;
  s.directions = 16;
  s.viewStepMm = s.visibilityStepMm = 0.5;
  s.targetNoise = 4e-3;
  for (IlluminationModel model : {IlluminationModel::DirectionalOcclusion, IlluminationModel::MultidirectionalOcclusion,
                                  IlluminationModel::HalfAngle, IlluminationModel::ShadowVolume,
                                  IlluminationModel::SphericalHarmonics, IlluminationModel::AmbientOcclusion}) {
    RenderRequest r; // the accuracy bench's scene (AccuracyBench.cpp), 48x48
    r.volume = &volume;
    r.transferFunction = TransferFunction::load("t1-skin");
    r.model = model;
    r.camera = framingCamera(volume.geometry, 30, 15);
    r.lights = lightsFor(model, {RenderLight{25, 20, glm::dvec3(1.0), 1.0}}, r.camera);
    r.width = r.height = 48;
    const ConvergenceEstimate truth = convergedReference(r, s);
    EffectGraph graph;
    RenderResult image = renderVolume(r, graph);
    std::vector<double> ms;
    for (int i = 0; i < 5; ++i) {
      const auto start = std::chrono::steady_clock::now();
      image = renderVolume(r, graph);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    RenderRequest c = r;
    modelInfo(model).converge(c);
    c.rayCast.stepMm = 0.05;
    c.rayCast.earlyTerminationOpacity = 1.0;
    EffectGraph convergedGraph;
    const RenderResult converged = renderVolume(c, convergedGraph);
    std::printf("| `%s` | %.3f | %.3f | %.3f | %.1f | noise %.4f (%d directions) |\n", modelInfo(model).name, rmse(image, truth.image),
                rmse(image, converged), rmse(converged, truth.image), ms[ms.size() / 2], truth.noiseRmse, truth.directions);
  }  return 0;
}
