#include "Pacs/PacsQuery.h"

#include "Core/Error.h"
#include "IO/DicomAttributes.h"
#include "Pacs/PacsAssociation.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <functional>
#include <memory>
#include <sstream>

namespace tv {

namespace {

/// Runs one C-FIND with `keys` and hands every matching answer to `take`.
void find(const PacsConnection& connection, DcmDataset& keys, const std::function<void(DcmDataset&)>& take) {
  PacsAssociation association(connection);
  association.propose(UID_FINDStudyRootQueryRetrieveInformationModel);
  association.open();
  const T_ASC_PresentationContextID context =
      association.contextFor(UID_FINDStudyRootQueryRetrieveInformationModel, "C-FIND (study root)");
  OFList<QRResponse*> responses;
  const OFCondition cond = association.sendFINDRequest(context, &keys, &responses);
  std::unique_ptr<void, std::function<void(void*)>> cleanup(&responses, [&](void*) {
    for (QRResponse* r : responses) delete r;
  });
  if (cond.bad()) association.fail("C-FIND failed", cond);
  for (QRResponse* response : responses) {
    if (response->m_status != STATUS_Pending && response->m_status != 0xff01 && response->m_status != STATUS_Success)
      throw InputError(connection.label(), "C-FIND refused: " + dimseStatusText(response->m_status));
    if (response->m_dataset == nullptr || response->m_status == STATUS_Success) continue;
    response->m_dataset->convertToUTF8(); // names in the PACS's character set become UTF-8
    take(*response->m_dataset);
  }
  association.close();
}

int intOf(DcmDataset& ds, const DcmTagKey& tag) {
  const auto value = dicom::getInt(ds, tag);
  return value ? int(*value) : -1;
}

} // namespace

void checkUid(const std::string& uid, const std::string& option) {
  bool ok = !uid.empty() && uid.size() <= 64 && uid.front() != '.' && uid.back() != '.' &&
            uid.find("..") == std::string::npos && uid.find_first_not_of("0123456789.") == std::string::npos;
  if (!ok) throw InputError(option, "not a DICOM UID (digits and dots, at most 64): '" + uid + "'");
}

void echoPacs(const PacsConnection& connection) {
  PacsAssociation association(connection);
  association.propose(UID_VerificationSOPClass);
  association.open();
  const OFCondition cond = association.sendECHORequest(association.contextFor(UID_VerificationSOPClass, "C-ECHO"));
  if (cond.bad()) association.fail("C-ECHO failed", cond);
  association.close();
}

std::vector<PacsStudy> findStudies(const PacsConnection& connection, const PacsStudyQuery& query) {
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
  keys.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192");
  keys.putAndInsertString(DCM_PatientID, query.patientId.c_str());
  keys.putAndInsertString(DCM_PatientName, query.patientName.c_str());
  keys.putAndInsertString(DCM_StudyInstanceUID, "");
  const std::string range =
      query.dateFrom.empty() && query.dateTo.empty() ? "" : query.dateFrom + "-" + query.dateTo;
  keys.putAndInsertString(DCM_StudyDate, range.c_str());
  keys.putAndInsertString(DCM_StudyDescription, "");
  keys.putAndInsertString(DCM_ModalitiesInStudy, query.modality.c_str());
  keys.putAndInsertString(DCM_NumberOfStudyRelatedSeries, "");
  std::vector<PacsStudy> studies;
  find(connection, keys, [&](DcmDataset& ds) {
    PacsStudy study;
    study.patientId = dicom::getString(ds, DCM_PatientID);
    study.patientName = dicom::getString(ds, DCM_PatientName);
    study.studyUid = dicom::getString(ds, DCM_StudyInstanceUID);
    study.date = dicom::getString(ds, DCM_StudyDate);
    study.description = dicom::getString(ds, DCM_StudyDescription);
    std::istringstream modalities(dicom::getString(ds, DCM_ModalitiesInStudy));
    for (std::string m; std::getline(modalities, m, '\\');)
      if (!m.empty()) study.modalities.push_back(m);
    study.seriesCount = intOf(ds, DCM_NumberOfStudyRelatedSeries);
    studies.push_back(study);
  });
  return studies;
}

std::vector<PacsSeries> findSeries(const PacsConnection& connection, const std::string& studyUid) {
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "SERIES");
  keys.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyUid.c_str());
  keys.putAndInsertString(DCM_SeriesInstanceUID, "");
  keys.putAndInsertString(DCM_Modality, "");
  keys.putAndInsertString(DCM_SeriesDescription, "");
  keys.putAndInsertString(DCM_SeriesNumber, "");
  keys.putAndInsertString(DCM_NumberOfSeriesRelatedInstances, "");
  std::vector<PacsSeries> series;
  find(connection, keys, [&](DcmDataset& ds) {
    PacsSeries s;
    s.studyUid = studyUid;
    s.seriesUid = dicom::getString(ds, DCM_SeriesInstanceUID);
    s.modality = dicom::getString(ds, DCM_Modality);
    s.description = dicom::getString(ds, DCM_SeriesDescription);
    s.number = intOf(ds, DCM_SeriesNumber);
    s.instanceCount = intOf(ds, DCM_NumberOfSeriesRelatedInstances);
    series.push_back(s);
  });
  return series;
}

std::vector<PacsInstance> findInstances(const PacsConnection& connection, const std::string& studyUid,
                                        const std::string& seriesUid) {
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "IMAGE");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyUid.c_str());
  keys.putAndInsertString(DCM_SeriesInstanceUID, seriesUid.c_str());
  keys.putAndInsertString(DCM_SOPInstanceUID, "");
  std::vector<PacsInstance> instances;
  find(connection, keys, [&](DcmDataset& ds) {
    instances.push_back({dicom::getString(ds, DCM_SeriesInstanceUID), dicom::getString(ds, DCM_SOPInstanceUID)});
  });
  return instances;
}

} // namespace tv
