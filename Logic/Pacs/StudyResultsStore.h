#pragma once
/// File → Send results to PACS: the results of a study folder as `seg export` writes them —
/// one DICOM SEG per time point of the study's tumor index (masks T1, T2, PET on the baseline
/// T1 grid, referencing that series) — written into `workFolder` and stored on the PACS by
/// C-STORE. The index uses `transformsFolder` when given (as `index --transforms` takes it),
/// else the study's saved transforms (STUDY/transforms, as `index --transforms-out` writes
/// them) when they are all there, else registers every series. Both SEGs lie on the baseline
/// T1 grid and so belong to the baseline study (patient, study, frame of reference copied).
#include "Core/Progress.h"
#include "Pacs/PacsStore.h"

#include <string>
#include <vector>

namespace tv {

/// Returns the outcome of each SEG instance; throws InputError for a study or PACS problem.
std::vector<PacsStoreOutcome> storeStudyResults(const PacsConnection& connection, const std::string& studyFolder,
                                                const std::string& transformsFolder, const std::string& workFolder,
                                                ProgressReporter& progress = silentProgress());

} // namespace tv
