#pragma once
/// `tumorvis study import`: an archive export — DICOM files in any folder layout, MR and PET
/// series of two or more dates, segmentations — turned into a study folder with the manifest
/// the sample study uses (study.json), so index, stats, change, compare and the workstation
/// take it unchanged.
///
/// planStudyImport decides everything from headers: the patient, the two time points (study
/// dates, earliest first), the role of every series (IO/SeriesRole.h) and the mask of each
/// series: a NIfTI file given for it, else the DICOM SEG or RTSTRUCT in the folder that
/// references it (by series UID, else by the SOP instances it names; IO/Segmentation.h reads
/// it onto the series' grid). A time point is a visit: study dates within
/// StudyImportOptions::visitWindowDays of its first date (a PET the day after the MR). Only
/// the reference T1 is required; a role with no series is absent from the study and noted.
/// Nothing is guessed silently: an ambiguity (two patients, more
/// than two visits, two T1 candidates, no reference T1, a series that fits no role, a NIfTI mask on
/// another grid, several segments or segmentation objects for one series, a segmentation
/// that references a series not in the folder) throws
/// InputError whose first line states the problem and whose further lines list the
/// candidates with their UIDs, descriptions and parameters; the options settle it.
/// writeImportedStudy then writes the folder atomically and never modifies the source.
#include "Core/Progress.h"
#include "IO/DicomSeriesScanner.h"
#include "IO/SeriesRole.h"

#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace tv {

struct StudyImportOptions {
  std::map<std::string, std::string> roles;  ///< series UID -> "T1", "T2", "PET" or "none"
  std::map<std::string, std::string> masks;  ///< series UID -> NIfTI mask on that series' grid
  std::map<std::string, std::string> segments; ///< series UID -> segment number or label of its SEG/RTSTRUCT
  std::string patientId;                     ///< needed when the folder holds several patients
  std::string referenceDate, followUpDate;   ///< YYYYMMDD (any date of the visit); needed with more than two visits
  /// Study dates within this many days of a visit's first date belong to that visit (MR and
  /// PET of one time point are often a few days apart); 0: every date is its own visit.
  int visitWindowDays = 7;
  std::string brainMask;                     ///< NIfTI brain mask on the reference T1's grid (study.json "brain_mask")
};

/// One image series as import sees it: scanned headers plus what decides its role.
struct ImportSeries {
  DicomSeries series;
  MrSequenceParameters parameters;
  std::string role;       ///< "T1", "T2", "PET" or "" (ignored)
  std::string roleReason; ///< "by parameters (...)", "--role", ...
  std::string maskFile;   ///< NIfTI mask given with --mask, empty if none
  int segmentation = -1;  ///< else the SEG/RTSTRUCT chosen for it (index into StudyImportPlan::segmentations)
  int segmentNumber = 0;
};

struct ImportTimePoint {
  std::string date;                ///< the visit's first study date
  std::vector<std::string> dates;  ///< every study date of the visit
  std::vector<std::string> studyUids;
  std::array<const ImportSeries*, 3> series{}; ///< by SeriesKind; nullptr: absent (only the reference T1 is required)
};

struct StudyImportPlan {
  std::string sourceFolder;
  std::string patientId, patientName;
  std::vector<ImportSeries> series;   ///< every image series of the patient
  std::array<ImportTimePoint, 2> timePoints;
  std::vector<std::string> skipped;   ///< "FILE: reason", as `info` lists them
  std::vector<SegmentationObject> segmentations; ///< every SEG/RTSTRUCT found (ImportSeries::segmentation)
  std::vector<std::string> notes;     ///< what was decided and why (one line each)
  std::string brainMask;              ///< NIfTI brain mask of the reference T1, checked against its grid; empty: none
};

/// Every image series of an archive folder with its guessed role, before any decision: what a
/// study browser shows and lets the user edit. Throws InputError only when the folder cannot
/// be read or holds no DICOM image.
struct ImportCandidates {
  std::string sourceFolder;
  std::vector<ImportSeries> series; ///< all patients, in scan order
  std::vector<std::string> skipped; ///< "FILE: reason", as `info` lists them
  std::vector<SegmentationObject> segmentations; ///< SEG and RTSTRUCT objects found
};
ImportCandidates scanImportCandidates(const std::string& folder, ProgressReporter& progress = silentProgress());

/// Decides the study from scanned candidates; throws InputError as described above.
StudyImportPlan planStudyImport(const ImportCandidates& candidates, const StudyImportOptions& options);
/// scanImportCandidates, then planStudyImport.
StudyImportPlan planStudyImport(const std::string& folder, const StudyImportOptions& options,
                                ProgressReporter& progress = silentProgress());

/// Writes the study folder: tpN/ROLE/ with the series' files (hard links where the file
/// system allows, else copies), masks/tpN_ROLE.nii.gz, study.json (format "tumorvis-study",
/// with the list of its files). An existing `outputFolder` is replaced only when it is an
/// imported study holding nothing but its own files. Returns the manifest as written.
nlohmann::json writeImportedStudy(const StudyImportPlan& plan, const std::string& outputFolder,
                               ProgressReporter& progress = silentProgress());

} // namespace tv
