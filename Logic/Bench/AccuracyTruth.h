#pragma once
/// `bench accuracy --truth`: every row's image against the brute-force reference
/// (Rendering/Reference) of its model, and every model at its default settings against the
/// reference on the analytic scenes. One converged reference per model and per value of
/// the settings that define what the model approximates (AO radius, cone angle and length,
/// SH disk radius and ray length, the light): quality knobs share it.
#include "Bench/AccuracyBench.h"
#include "Rendering/Reference/ReferenceLighting.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tv::bench {

struct TruthSettings {
  reference::ReferenceSettings reference{64, 0.5, 0.5, 1}; ///< directions, visibility step, view step, seed
};

/// The references made so far, with their error estimates (N against 4N directions).
struct TruthReferenceInfo {
  std::string model, key;
  double noiseRmse = 0; ///< RMSE(N, 4N) / sqrt(5): the 4N image's own Monte Carlo noise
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
