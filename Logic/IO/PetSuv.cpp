#include "IO/PetSuv.h"

#include "IO/DicomAttributes.h"

#include <cmath>

namespace tv {

SuvConversion computeSuvBodyWeight(const PetAttributes& pet) {
  SuvConversion out;
  out.units = pet.units.empty() ? "unknown" : pet.units;
  auto refuse = [&](const std::string& why) {
    out.available = false;
    out.factor = 1.0;
    out.reason = why;
    return out;
  };
  if (pet.units != "BQML") return refuse("Units (0054,1001) is '" + pet.units + "', not BQML");
  if (pet.correctedImage.find("ATTN") == std::string::npos)
    return refuse("CorrectedImage (0028,0051) lacks ATTN: not attenuation corrected");
  if (pet.correctedImage.find("DECY") == std::string::npos)
    return refuse("CorrectedImage (0028,0051) lacks DECY: not decay corrected");
  if (pet.decayCorrection != "START" && pet.decayCorrection != "ADMIN")
    return refuse("DecayCorrection (0054,1102) is '" + pet.decayCorrection + "', not START or ADMIN");
  if (!(pet.injectedDoseBq > 0)) return refuse("RadionuclideTotalDose (0018,1074) missing or zero");
  if (!(pet.halfLifeSeconds > 0)) return refuse("RadionuclideHalfLife (0018,1075) missing or zero");
  if (!(pet.patientWeightKg > 0)) return refuse("PatientWeight (0010,1030) missing or zero");

  double decay = 1.0;
  if (pet.decayCorrection == "START") {
    std::optional<double> injection;
    if (pet.injectionDateTime.size() >= 12)
      injection = dicom::secondsOf(pet.injectionDateTime.substr(0, 8), pet.injectionDateTime.substr(8));
    else if (!pet.injectionTime.empty())
      injection = dicom::secondsOf(pet.seriesDate, pet.injectionTime);
    if (!injection) return refuse("RadiopharmaceuticalStartTime (0018,1072) missing");
    auto reference = dicom::secondsOf(pet.seriesDate, pet.seriesTime);
    if (!reference) return refuse("SeriesTime (0008,0031) missing");
    auto acquisition = dicom::secondsOf(pet.earliestAcquisitionDate.empty() ? pet.seriesDate
                                                                             : pet.earliestAcquisitionDate,
                                        pet.earliestAcquisitionTime);
    // QIBA: a series time after the earliest acquisition means it was rewritten by
    // post-processing; then the acquisition time is the best estimate of the scan start.
    if (acquisition && *acquisition < *reference) reference = acquisition;
    const double elapsed = *reference - *injection;
    if (elapsed < 0) return refuse("injection time is after the scan start");
    if (elapsed > 24 * 3600.0) return refuse("more than 24 h between injection and scan");
    decay = std::exp(-std::log(2.0) * elapsed / pet.halfLifeSeconds);
  }
  out.available = true;
  out.factor = pet.patientWeightKg * 1000.0 / (pet.injectedDoseBq * decay);
  out.units = "SUVbw";
  out.reason = "body weight SUV, decay-corrected dose " + std::to_string(pet.injectedDoseBq * decay / 1e6) + " MBq";
  return out;
}

} // namespace tv
