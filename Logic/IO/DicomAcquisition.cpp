#include "IO/DicomAcquisition.h"

#include "IO/DicomAttributes.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>

#include <cmath>

namespace tv {

namespace {

void putCode(DcmItem& item, const char* value, const char* scheme, const char* meaning) {
  item.putAndInsertString(DCM_CodeValue, value);
  item.putAndInsertString(DCM_CodingSchemeDesignator, scheme);
  item.putAndInsertString(DCM_CodeMeaning, meaning);
}

DcmItem& newItem(DcmItem& parent, const DcmTagKey& sequence) {
  DcmItem* item = nullptr;
  parent.findOrCreateSequenceItem(sequence, item, -2); // -2: append a new item
  return *item;
}

} // namespace

void putMrImageModule(DcmItem& ds, const MrAcquisition& mr) {
  using dicom::decimalText;
  ds.putAndInsertString(DCM_ScanningSequence, mr.scanningSequence.c_str());
  ds.putAndInsertString(DCM_SequenceVariant, mr.sequenceVariant.c_str());
  ds.putAndInsertString(DCM_ScanOptions, mr.scanOptions.c_str());
  ds.putAndInsertString(DCM_MRAcquisitionType, mr.acquisitionType.c_str());
  if (!mr.sequenceName.empty()) ds.putAndInsertString(DCM_SequenceName, mr.sequenceName.c_str());
  ds.putAndInsertString(DCM_RepetitionTime, decimalText(mr.repetitionTimeMs).c_str());
  ds.putAndInsertString(DCM_EchoTime, decimalText(mr.echoTimeMs).c_str());
  ds.putAndInsertString(DCM_EchoTrainLength, std::to_string(mr.echoTrainLength).c_str());
  // Type 2C: present exactly when the sequence inverts (ScanningSequence contains IR).
  if (mr.scanningSequence.find("IR") != std::string::npos)
    ds.putAndInsertString(DCM_InversionTime, decimalText(mr.inversionTimeMs).c_str());
  ds.putAndInsertString(DCM_FlipAngle, decimalText(mr.flipAngleDeg).c_str());
  ds.putAndInsertString(DCM_NumberOfAverages, "1");
  ds.putAndInsertString(DCM_ImagedNucleus, "1H");
  ds.putAndInsertString(DCM_EchoNumbers, "1");
  ds.putAndInsertString(DCM_MagneticFieldStrength, decimalText(mr.magneticFieldStrengthT).c_str());
  // Larmor frequency of 1H: 42.577478 MHz/T.
  ds.putAndInsertString(DCM_ImagingFrequency, decimalText(std::round(42.577478 * mr.magneticFieldStrengthT * 1e4) / 1e4).c_str());
  if (!mr.contrastAgent.empty()) {
    ds.putAndInsertString(DCM_ContrastBolusAgent, mr.contrastAgent.c_str());
    ds.putAndInsertString(DCM_ContrastBolusRoute, "IV");
    if (mr.contrastVolumeMl > 0) ds.putAndInsertString(DCM_ContrastBolusVolume, decimalText(mr.contrastVolumeMl).c_str());
    if (!mr.contrastIngredient.empty()) ds.putAndInsertString(DCM_ContrastBolusIngredient, mr.contrastIngredient.c_str());
  }
}

void putPetModules(DcmItem& ds, const PetAcquisition& pet, const std::string& seriesDate, const std::string& seriesTime,
                   int imageIndex, int numberOfSlices) {
  using dicom::decimalText;
  // PET Series module.
  ds.putAndInsertString(DCM_Units, pet.units.c_str());
  ds.putAndInsertString(DCM_CountsSource, "EMISSION");
  ds.putAndInsertString(DCM_SeriesType, "STATIC\\IMAGE");
  ds.putAndInsertString(DCM_NumberOfSlices, std::to_string(numberOfSlices).c_str());
  ds.putAndInsertString(DCM_CorrectedImage, pet.correctedImage.c_str());
  ds.putAndInsertString(DCM_DecayCorrection, pet.decayCorrection.c_str());
  ds.putAndInsertString(DCM_CollimatorType, pet.collimatorType.c_str());
  ds.putAndInsertString(DCM_ReconstructionMethod, pet.reconstructionMethod.c_str());
  ds.putAndInsertString(DCM_AttenuationCorrectionMethod, pet.attenuationCorrectionMethod.c_str());

  // PET Isotope module.
  DcmItem* drug = nullptr;
  ds.findOrCreateSequenceItem(DCM_RadiopharmaceuticalInformationSequence, drug, 0);
  putCode(newItem(*drug, DCM_RadionuclideCodeSequence), pet.radionuclideCode.c_str(), pet.radionuclideScheme.c_str(),
          pet.radionuclideMeaning.c_str());
  drug->putAndInsertString(DCM_Radiopharmaceutical, pet.radiopharmaceutical.c_str());
  if (!pet.radiopharmaceuticalCode.empty())
    putCode(newItem(*drug, DCM_RadiopharmaceuticalCodeSequence), pet.radiopharmaceuticalCode.c_str(), "SCT",
            pet.radiopharmaceuticalMeaning.c_str());
  drug->putAndInsertString(DCM_RadiopharmaceuticalRoute, "Intravenous");
  if (!pet.injectionTime.empty()) {
    drug->putAndInsertString(DCM_RadiopharmaceuticalStartTime, pet.injectionTime.c_str());
    if (!pet.injectionDate.empty())
      drug->putAndInsertString(DCM_RadiopharmaceuticalStartDateTime, (pet.injectionDate + pet.injectionTime).c_str());
  }
  if (pet.injectedDoseBq > 0) drug->putAndInsertString(DCM_RadionuclideTotalDose, decimalText(pet.injectedDoseBq).c_str());
  drug->putAndInsertString(DCM_RadionuclideHalfLife, decimalText(pet.halfLifeSeconds).c_str());
  drug->putAndInsertString(DCM_RadionuclidePositronFraction, decimalText(pet.positronFraction).c_str());

  // NM/PET Patient Orientation module: recumbent, supine, head first (CID 19, 20, 21).
  DcmItem& orientation = newItem(ds, DCM_PatientOrientationCodeSequence);
  putCode(orientation, "102538003", "SCT", "recumbent");
  putCode(newItem(orientation, DCM_PatientOrientationModifierCodeSequence), "40199007", "SCT", "supine");
  putCode(newItem(ds, DCM_PatientGantryRelationshipCodeSequence), "102540008", "SCT", "headfirst");

  // PET Image module. The frame starts at the series time. Over a frame of length T the
  // activity decays by the mean factor lambda*T / (1 - exp(-lambda*T)); the frame's
  // reference time is when the activity equals that mean, counted from the decay
  // correction's reference (series start for START, the injection for ADMIN).
  const double lambda = std::log(2.0) / pet.halfLifeSeconds;
  const double lt = lambda * pet.frameDurationSeconds;
  const double inFrame = lt > 0 ? lt / (1.0 - std::exp(-lt)) : 1.0;
  double sinceReference = 0;
  if (pet.decayCorrection == "ADMIN") {
    const auto start = dicom::secondsOf(seriesDate, seriesTime);
    const auto injection = dicom::secondsOf(pet.injectionDate.empty() ? seriesDate : pet.injectionDate, pet.injectionTime);
    if (start && injection) sinceReference = *start - *injection;
  }
  const double referenceTime = sinceReference + std::log(inFrame) / lambda;
  ds.putAndInsertString(DCM_ImageIndex, std::to_string(imageIndex).c_str());
  ds.putAndInsertString(DCM_FrameReferenceTime, decimalText(referenceTime * 1000.0).c_str());
  ds.putAndInsertString(DCM_ActualFrameDuration, std::to_string(std::lround(pet.frameDurationSeconds * 1000.0)).c_str());
  // Type 1C: required unless DecayCorrection is NONE.
  if (pet.decayCorrection != "NONE")
    ds.putAndInsertString(DCM_DecayFactor, decimalText(std::exp(lambda * referenceTime)).c_str());
  ds.putAndInsertString(DCM_SliceSensitivityFactor, "1");
}

} // namespace tv
