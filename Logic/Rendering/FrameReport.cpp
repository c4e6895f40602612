#include "Rendering/FrameReport.h"

namespace tv {

nlohmann::json frameReport(const RenderResult& result, double totalMs) {
  return {{"total_ms", totalMs}, {"passes", result.passMs}, {"samples", result.samples}, {"built", result.built},
          {"model", result.model}, {"notes", result.notes}, {"working_bytes", result.workingBytes}};
}

} // namespace tv
