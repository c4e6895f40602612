#include "IO/SeriesRole.h"

#include "Core/NumberText.h"

#include <cctype>
#include <cstdio>
#include <vector>

namespace tv {

namespace {

std::optional<std::string> roleByParameters(const MrSequenceParameters& p) {
  if (!p.repetitionTimeMs || !p.echoTimeMs) return std::nullopt;
  const double tr = *p.repetitionTimeMs, te = *p.echoTimeMs, ti = p.inversionTimeMs.value_or(0.0);
  if (te >= 60.0 && tr >= 1500.0) return std::string("T2");
  if (te <= 30.0 && tr <= 1000.0) return std::string("T1");
  if (te <= 15.0 && ti >= 300.0 && ti <= 1500.0) return std::string("T1");
  return std::string();
}

/// Upper-case tokens split at anything but letters, digits and '+' ("t1_mprage+C" -> T1, MPRAGE+C).
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (char c : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '+') {
      current += char(std::toupper(static_cast<unsigned char>(c)));
    } else if (!current.empty()) {
      out.push_back(current);
      current.clear();
    }
  }
  return out;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

/// "T1" but not "T10": the weighting tokens may carry a suffix such as W or +C.
bool isWeightingToken(const std::string& token, const std::string& weighting) {
  return startsWith(token, weighting) && (token.size() == weighting.size() || !std::isdigit(static_cast<unsigned char>(token[weighting.size()])));
}

} // namespace

SeriesRoleGuess classifySeriesRole(const std::string& modality, const MrSequenceParameters& parameters,
                                   const std::string& seriesDescription) {
  if (modality == "PT") return {"PET", "modality PT"};
  if (modality != "MR") return {"", "modality " + (modality.empty() ? std::string("(none)") : modality) + " is neither MR nor PT"};
  if (const auto byParameters = roleByParameters(parameters)) {
    if (byParameters->empty()) return {"", describeParameters(parameters) + " fit neither T1 nor T2 weighting"};
    return {*byParameters, "by parameters (" + describeParameters(parameters) + ")"};
  }
  static const char* t1Words[] = {"MPRAGE", "SPGR", "FLASH", "BRAVO", "VIBE"};
  static const char* t2Words[] = {"TSE", "FLAIR"};
  std::string t1Hit, t2Hit;
  std::vector<std::string> words = tokens(seriesDescription + " " + parameters.protocolName);
  // "MP-RAGE" splits into MP, RAGE: join neighbours so it reads as one word.
  for (std::size_t n = 0; n + 1 < words.size(); ++n)
    if (words[n] == "MP" && words[n + 1] == "RAGE") words.push_back("MPRAGE");
  for (const std::string& w : words) {
    if (isWeightingToken(w, "T1") && t1Hit.empty()) t1Hit = w;
    if (isWeightingToken(w, "T2") && t2Hit.empty()) t2Hit = w;
    for (const char* k : t1Words)
      if (startsWith(w, k) && t1Hit.empty()) t1Hit = w;
    for (const char* k : t2Words)
      if (startsWith(w, k) && t2Hit.empty()) t2Hit = w;
  }
  const std::string missing = !parameters.repetitionTimeMs ? "no RepetitionTime" : "no EchoTime";
  if (!t1Hit.empty() && !t2Hit.empty())
    return {"", missing + "; description names both T1 ('" + t1Hit + "') and T2 ('" + t2Hit + "')"};
  if (!t1Hit.empty()) return {"T1", missing + "; by keyword '" + t1Hit + "'"};
  if (!t2Hit.empty()) return {"T2", missing + "; by keyword '" + t2Hit + "'"};
  return {"", missing + " and no T1/T2 keyword in the description"};
}

std::string describeParameters(const MrSequenceParameters& p) {
  std::string out;
  auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (p.repetitionTimeMs) add("TR " + shortNumber(*p.repetitionTimeMs) + " ms");
  if (p.echoTimeMs) add("TE " + shortNumber(*p.echoTimeMs) + " ms");
  if (p.inversionTimeMs) add("TI " + shortNumber(*p.inversionTimeMs) + " ms");
  if (!p.scanningSequence.empty()) add(p.scanningSequence);
  if (!p.contrastAgent.empty()) add("contrast " + p.contrastAgent);
  return out.empty() ? "no sequence parameters" : out;
}

} // namespace tv
