#pragma once
/// C-ECHO and C-FIND (Study Root) against a PACS: studies by patient, name, date range and
/// modality; the series of a study; the instances of a study or series (what a retrieve
/// expects). Strings come back in UTF-8 by the answers' SpecificCharacterSet.
#include "Pacs/PacsConnection.h"

#include <string>
#include <vector>

namespace tv {

struct PacsStudy {
  std::string patientId, patientName, studyUid, date, description;
  std::vector<std::string> modalities;
  int seriesCount = -1; ///< NumberOfStudyRelatedSeries, -1 when the PACS does not say
};

struct PacsSeries {
  std::string studyUid, seriesUid, modality, description;
  int number = -1;        ///< SeriesNumber, -1 when absent
  int instanceCount = -1; ///< NumberOfSeriesRelatedInstances, -1 when the PACS does not say
};

struct PacsInstance {
  std::string seriesUid, sopInstanceUid;
};

/// Empty fields match everything. `patientName` may hold DICOM wildcards (* and ?); dates are
/// YYYYMMDD, either end may be empty (an open range).
struct PacsStudyQuery {
  std::string patientId, patientName, dateFrom, dateTo, modality;
};

/// Throws InputError naming the PACS unless it answers a C-ECHO with success.
void echoPacs(const PacsConnection& connection);
std::vector<PacsStudy> findStudies(const PacsConnection& connection, const PacsStudyQuery& query);
std::vector<PacsSeries> findSeries(const PacsConnection& connection, const std::string& studyUid);
/// Every instance of the study (or of one series when `seriesUid` is given), C-FIND at IMAGE level.
std::vector<PacsInstance> findInstances(const PacsConnection& connection, const std::string& studyUid,
                                        const std::string& seriesUid = "");

/// Throws InputError naming `option` unless `uid` is a DICOM UID (digits and dots, at most
/// 64 characters, no empty component): such a UID is also a safe file name.
void checkUid(const std::string& uid, const std::string& option);

} // namespace tv
