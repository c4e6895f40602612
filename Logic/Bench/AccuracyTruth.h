#pragma once
/// `bench accuracy --truth`: every row's image against the brute-force reference
/// (Rendering/Reference) of its model, and every model at its default settings against the
/// reference on the analytic scenes. One converged reference per model and per value of
/// the settings that define what the model approximates (AO radius, cone angle and length,
/// SH disk radius and ray length, the light): quality knobs share it, and so do models whose
/// definitions are the same (none and phong).
#include "Bench/AccuracyBench.h"
#include "Rendering/Reference/ReferenceLighting.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tv::bench {

struct TruthSettings {
  /// Directions start at 2 x 16 and double until the reference's estimated noise is below
  /// 4e-3 (a tenth of the smallest model errors against it, ~0.01-0.02: it adds under 5 % to
  /// them in quadrature); steps 0.5 mm.
  reference::ReferenceSettings reference{16, 0.5, 0.5, 1, 4e-3, 1024}; ///< directions, visibility step, view step, seed, noise, max
};

/// The references made so far, with their error estimates.
struct TruthReferenceInfo {
  std::string model, key;
  double noiseRmse = 0; ///< the reference's own Monte Carlo noise (ReferenceRenderer.h's estimate)
  int directions = 0;   ///< per point, that the noise target took
  double seconds = 0;
};

class TruthReferences {
public:
  explicit TruthReferences(const TruthSettings& settings, ProgressReporter& progress = silentProgress());
  ~TruthReferences();
  /// RMSE of `image` (rendered for `request`) against the reference of the request.
  double rmseAgainstTruth(const RenderRequest& request, const RenderResult& image);
  std::vector<TruthReferenceInfo> references() const;
  /// For AccuracySettings::againstTruth.
  std::function<double(const RenderRequest&, const RenderResult&)> hook();

private:
  struct Cached;
  TruthSettings settings_;
  ProgressReporter& progress_;
  std::map<std::string, std::unique_ptr<Cached>> cache_;
};

struct TruthSceneRow {
  std::string scene, model;
  double rmse = 0;      ///< the model at its default settings against the reference
  double noiseRmse = 0; ///< the reference's own Monte Carlo noise
};

/// Every model of `settings.models` (empty: all but auto) on each analytic scene.
std::vector<TruthSceneRow> runTruthScenes(const AccuracySettings& settings, TruthReferences& references,
                                          ProgressReporter& progress = silentProgress());

} // namespace tv::bench
