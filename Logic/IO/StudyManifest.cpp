#include "IO/StudyManifest.h"

#include "Core/Error.h"
#include "Core/PendingFolder.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>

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
    if (j.contains("brain_mask")) m.brainMask = (fs::path(m.root) / j.at("brain_mask").get<std::string>()).string();
    const auto& tps = j.at("timepoints");
    if (tps.size() != 2) throw InputError(file.string(), "expected 2 time points, found " + std::to_string(tps.size()));
    for (std::size_t t = 0; t < 2; ++t) {
      StudyTimePoint& tp = m.timePoints[t];
      tp.name = tps[t].at("name").get<std::string>();
      tp.date = tps[t].value("date", "");
      const auto& series = tps[t].at("series");
      for (int k = 0; k < 3; ++k) {
        if (!series.contains(seriesKindName(k))) {
          if (t == 0 && k == SeriesT1)
            throw InputError(file.string(), std::string("no T1 series in ") + tp.name + ": the reference of every study");
          continue;
        }
        const auto& s = series.at(seriesKindName(k));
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

std::set<std::string> replaceableStudyFiles(const std::string& folder, const std::string& format) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(folder, ec);
  if (!fs::exists(status)) return {};
  if (!fs::is_directory(status)) throw InputError(folder, "exists and is not a folder; refusing to overwrite it");
  if (fs::is_empty(folder, ec)) return {};
  const fs::path manifestPath = fs::path(folder) / "study.json";
  nlohmann::json manifest;
  std::ifstream in(manifestPath);
  if (in) manifest = nlohmann::json::parse(in, nullptr, false);
  if (!manifest.is_object() || manifest.value("format", "") != format)
    throw InputError(folder, "exists and is not a folder Tumorvis wrote (" + format + "); refusing to overwrite it");
  if (!manifest.contains("files") || !manifest["files"].is_array())
    throw InputError(folder, "study folder without the list of its files (older version); remove it yourself to write it anew");
  std::set<std::string> owned;
  for (const auto& file : manifest["files"]) {
    if (!file.is_string()) throw InputError(manifestPath.string(), "malformed files list");
    const fs::path p = fs::path(file.get<std::string>()).lexically_normal();
    // A listed path must stay inside the study: "../x" or "/x" would let a manifest name any file.
    if (p.empty() || p.is_absolute() || *p.begin() == "..")
      throw InputError(manifestPath.string(), "files list names " + file.get<std::string>() + ", outside the study");
    owned.insert(p.generic_string());
  }
  checkFolderHoldsOnly(folder, owned);
  return owned;
}

} // namespace tv
