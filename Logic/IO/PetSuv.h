#pragma once
/// Standardized uptake value (body weight) of PET series, following the QIBA vendor-neutral
/// rules: Units BQML, attenuation- and decay-corrected (DECY) to the series START (or to
/// ADMIN), injected dose, half-life, injection time and patient weight present, the scan
/// reference time not after the earliest acquisition. Otherwise values stay Bq/ml and the
/// reason is given.
#include <string>

namespace tv {

/// The PET attributes SUV needs, as read from the first slice of a series.
struct PetAttributes {
  std::string units;             ///< (0054,1001)
  std::string decayCorrection;   ///< (0054,1102) START, ADMIN or NONE
  std::string correctedImage;    ///< (0028,0051) e.g. "ATTN\DECY"
  double injectedDoseBq = 0;     ///< RadionuclideTotalDose (0018,1074)
  double halfLifeSeconds = 0;    ///< RadionuclideHalfLife (0018,1075)
  std::string injectionDateTime; ///< RadiopharmaceuticalStartDateTime (0018,1078), DT
  std::string injectionTime;     ///< RadiopharmaceuticalStartTime (0018,1072), TM
  double patientWeightKg = 0;    ///< (0010,1030)
  std::string seriesDate, seriesTime;
  std::string earliestAcquisitionDate, earliestAcquisitionTime;
};

struct SuvConversion {
  bool available = false;
  double factor = 1.0;     ///< SUV = stored value (Bq/ml) * factor
  std::string units = "BQML";
  std::string reason;      ///< why SUV is not available, or how it was derived
};

SuvConversion computeSuvBodyWeight(const PetAttributes& pet);

} // namespace tv
