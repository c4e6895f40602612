#pragma once
/// What a written DICOM image says about its acquisition: the MR Image module's sequence
/// parameters (what an importer tells T1 from T2 by), and the PET Series, PET Isotope,
/// PET Image and NM/PET Patient Orientation modules (what SUV is computed from). Plain data,
/// filled by the sample-study design or by tests, written by DicomSeriesWriter. Types of
/// the attributes follow PS3.3 (MR Image C.8.3.1, PET C.8.9); defaults are a plain T1
/// spin echo and an F-18 static PET scan, so a default-written series is conformant.
#include <string>

class DcmItem;

namespace tv {

/// MR Image module. Times in ms, as DICOM stores them.
struct MrAcquisition {
  std::string scanningSequence = "SE";  ///< (0018,0020) SE, IR, GR, EP, RM; several as "GR\IR"
  std::string sequenceVariant = "NONE"; ///< (0018,0021) SK, MTC, SS, TRSS, SP, MP, OSP, NONE
  std::string scanOptions;              ///< (0018,0022) type 2: may stay empty
  std::string acquisitionType = "2D";   ///< MRAcquisitionType (0018,0023): 2D or 3D
  std::string sequenceName;             ///< (0018,0024) type 3: written when not empty
  double repetitionTimeMs = 500;        ///< (0018,0080)
  double echoTimeMs = 15;               ///< (0018,0081)
  double inversionTimeMs = 0;           ///< (0018,0082): written when ScanningSequence has IR
  double flipAngleDeg = 90;             ///< (0018,1314)
  int echoTrainLength = 1;              ///< (0018,0091)
  double magneticFieldStrengthT = 3.0;  ///< (0018,0087); ImagingFrequency (0018,0084) follows for 1H
  /// Contrast/Bolus module (0018,0010...): empty when no contrast agent was given.
  std::string contrastAgent;
  std::string contrastIngredient;       ///< (0018,1048) e.g. GADOLINIUM
  double contrastVolumeMl = 0;          ///< (0018,1041), written when > 0
};

/// PET Series, PET Isotope and PET Image modules of a static, single-bed scan.
struct PetAcquisition {
  std::string units = "BQML";                      ///< (0054,1001)
  std::string decayCorrection = "START";           ///< (0054,1102) START, ADMIN or NONE
  std::string correctedImage = "ATTN\\DECY\\SCAT"; ///< (0028,0051)
  std::string radiopharmaceutical = "FDG";         ///< (0018,0031)
  /// RadiopharmaceuticalCodeSequence (0054,0304), SNOMED CT (CID 4021); empty: not written.
  std::string radiopharmaceuticalCode = "35321007", radiopharmaceuticalMeaning = "Fluorodeoxyglucose F^18^";
  std::string injectionTime;                       ///< RadiopharmaceuticalStartTime (0018,1072), TM
  std::string injectionDate;                       ///< with injectionTime: ...StartDateTime (0018,1078)
  double injectedDoseBq = 0;                       ///< RadionuclideTotalDose (0018,1074), written when > 0
  double halfLifeSeconds = 6586.2;                 ///< RadionuclideHalfLife (0018,1075), F-18
  double positronFraction = 0.9673;                ///< (0018,1076), F-18
  /// RadionuclideCodeSequence (0054,0300): F-18 in SNOMED CT (CID 4020).
  std::string radionuclideCode = "77004003", radionuclideScheme = "SCT", radionuclideMeaning = "^18^Fluorine";
  double frameDurationSeconds = 600;               ///< ActualFrameDuration (0018,1242)
  std::string reconstructionMethod = "OSEM";       ///< (0054,1103)
  std::string attenuationCorrectionMethod = "CT";  ///< (0054,1101)
  std::string collimatorType = "NONE";             ///< (0018,1181): NONE for septa-less 3D PET
};

/// MR Image module (and Contrast/Bolus when an agent is set) into one slice's dataset.
void putMrImageModule(DcmItem& dataset, const MrAcquisition& mr);

/// PET Series, Isotope, Image and Patient Orientation modules into one slice's dataset of a
/// series that starts at seriesDate/seriesTime (DA/TM): `imageIndex` counts from 1 to
/// `numberOfSlices`. FrameReferenceTime and DecayFactor follow from the half-life, the
/// frame duration and the decay correction's reference time.
void putPetModules(DcmItem& dataset, const PetAcquisition& pet, const std::string& seriesDate,
                   const std::string& seriesTime, int imageIndex, int numberOfSlices);

} // namespace tv
