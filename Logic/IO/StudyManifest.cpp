#include "IO/StudyManifest.h"

#include "Core/Error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace tv {

StudyManifest readStudyManifest(const std::string& folder) {
  const fs::path file = fs::path(folder) / "study.json";
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "no study manifest (is this a Tumorvis study folder?)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("malformed JSON: ") + e.what());
  }
  StudyManifest m;
  m.root = fs::absolute(folder).lexically_normal().string();
  try {
    m.patientName = j.at("patient").value("name", "");
    m.patientId = j.at("patient").value("id", "");
    const auto& tps = j.at("timepoints");
    if (tps.size() != 2) throw InputError(file.string(), "expected 2 time points, found " + std::to_string(tps.size()));
    for (std::size_t t = 0; t < 2; ++t) {
      StudyTimePoint& tp = m.timePoints[t];
      tp.name = tps[t].at("name").get<std::string>();
      tp.date = tps[t].value("date", "");
      for (int k = 0; k < 3; ++k) {
        const auto& s = tps[t].at("series").at(seriesKindName(k));
        StudySeriesEntry& e = tp.series[std::size_t(k)];
        e.folder = (fs::path(m.root) / s.at("folder").get<std::string>()).string();
        e.uid = s.value("uid", "");
        e.modality = s.value("modality", "");
        e.description = s.value("description", "");
        if (s.contains("mask")) e.mask = (fs::path(m.root) / s.at("mask").get<std::string>()).string();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("missing or malformed field: ") + e.what());
  }
  return m;
}

} // namespace tv
