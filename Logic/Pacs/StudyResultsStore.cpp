#include "Pacs/StudyResultsStore.h"

#include "IO/DicomSeriesScanner.h"
#include "IO/StudyManifest.h"
#include "IO/TumorIndexSeg.h"
#include "Tumor/StudyTumorIndex.h"

#include <filesystem>

namespace tv {

std::vector<PacsStoreOutcome> storeStudyResults(const PacsConnection& connection, const std::string& studyFolder,
                                                const std::string& transformsFolder, const std::string& workFolder,
                                                ProgressReporter& progress) {
  validatePacsConnection(connection);
  const StudyManifest study = readStudyManifest(studyFolder);
  StudyTumorIndexOptions options;
  const std::string saved = studyFolder + "/transforms";
  if (!transformsFolder.empty()) options.transformsFolder = transformsFolder;
  else if (hasStudyTransforms(study, saved)) options.transformsFolder = saved;
  const StudyTumorIndex index = buildStudyTumorIndex(study, options, progress);
  const DicomSeries reference = scanDicom(study.timePoints[0].series[SeriesT1].folder).series.at(0);
  std::filesystem::create_directories(workFolder);
  std::vector<std::string> files;
  for (int timePoint = 1; timePoint <= 2; ++timePoint) {
    progress.step(0.9, "writing the SEG of time point " + std::to_string(timePoint));
    const DicomSegDocument document =
        tumorIndexSegDocument(index.index, studyFolder, reference, timePoint, /*regions=*/false);
    files.push_back(workFolder + "/tp" + std::to_string(timePoint) + "_seg.dcm");
    writeDicomSeg(document, files.back());
  }
  return storeToPacs(connection, files, progress);
}

} // namespace tv
