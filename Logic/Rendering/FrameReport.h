#pragma once
/// The report of one rendered frame: an entry of `tumorvis render --json`'s "frames" and the
/// Python RenderResult.frame. {"total_ms", "passes": {PASS: ms}, "samples", "built": [...],
/// "model", "notes": [...], "working_bytes"}
#include "Rendering/RenderResult.h"

#include <nlohmann/json.hpp>

namespace tv {

nlohmann::json frameReport(const RenderResult& result, double totalMs);

} // namespace tv
