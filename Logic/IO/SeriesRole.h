#pragma once
/// The role of an image series in a Tumorvis study (T1, T2 or PET), decided from what the
/// DICOM headers say. PT is PET. An MR series is classified by its sequence parameters
/// first, and by SeriesDescription/ProtocolName keywords only when TR or TE is missing:
///   T2  when TE >= 60 ms and TR >= 1500 ms (spin echo / TSE T2; FLAIR, TI >= 1500 ms, too:
///       for tumours it is read as the T2-weighted series)
///   T1  when TE <= 30 ms and TR <= 1000 ms (spin-echo T1, SPGR/FLASH), or TE <= 15 ms with an
///       inversion time of 300..1500 ms (MPRAGE-like IR-prepared gradient echo)
///   none otherwise (PD, T2*, diffusion ... fit neither weighting)
/// Keywords: T1 (T1, T1W, T1+C, MPRAGE, MP-RAGE, SPGR, FLASH, BRAVO, VIBE), T2 (T2, T2W,
/// TSE, FLAIR); a description that names both, or neither, gives none.
#include <optional>
#include <string>

namespace tv {

/// What an MR header says about its sequence (units: ms).
struct MrSequenceParameters {
  std::optional<double> repetitionTimeMs, echoTimeMs, inversionTimeMs;
  std::string scanningSequence;  ///< e.g. "SE", "GR\IR"
  std::string sequenceVariant;   ///< e.g. "SK\SP\MP"
  std::string contrastAgent;     ///< ContrastBolusAgent, empty when none was given
  std::string protocolName;
};

struct SeriesRoleGuess {
  std::string role;   ///< "T1", "T2", "PET", or "" when the series fits none
  std::string reason; ///< "by parameters (TR 2000 ms, TE 3 ms, TI 900 ms)", "by keyword 'FLAIR'" ...
};

SeriesRoleGuess classifySeriesRole(const std::string& modality, const MrSequenceParameters& parameters,
                                   const std::string& seriesDescription);

/// "TR 2000 ms, TE 3 ms, TI 900 ms, GR\IR, contrast GADOVIST" (what is known), for listings.
std::string describeParameters(const MrSequenceParameters& parameters);

} // namespace tv
