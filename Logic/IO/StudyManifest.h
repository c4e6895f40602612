#pragma once
/// A study folder as `tumorvis sample-data` and `study import` write it (study.json): two
/// time points, each with up to three series folders (T1, T2, PET) and their tumor masks;
/// the reference is the T1 of the first time point, the only series every study has. A
/// patient without PET (or without a T2, or a follow-up T1) has no entry for it: its bits of
/// the tumor index stay empty and the tools say the series is absent.
#include <array>
#include <set>
#include <string>

namespace tv {

enum SeriesKind { SeriesT1 = 0, SeriesT2 = 1, SeriesPet = 2 };
inline const char* seriesKindName(int kind) { return kind == SeriesT1 ? "T1" : kind == SeriesT2 ? "T2" : "PET"; }

struct StudySeriesEntry {
  std::string folder;   ///< absolute path of the DICOM series folder
  std::string uid;
  std::string modality;
  std::string description;
  std::string mask;     ///< absolute path of the mask NIfTI, empty if none
  /// Whether the study has this series (only the reference T1 is required).
  bool present() const { return !folder.empty(); }
};

struct StudyTimePoint {
  std::string name;
  std::string date;
  std::array<StudySeriesEntry, 3> series; ///< by SeriesKind
};

struct StudyManifest {
  std::string root;
  std::string patientName, patientId;
  std::array<StudyTimePoint, 2> timePoints;
  /// Absolute path of the reference T1's brain mask (NIfTI, its grid; study.json
  /// "brain_mask", relative to the folder), empty if none.
  std::string brainMask;
};

/// The entries of the study folder at `folder` that a new run of its writer may replace: empty
/// when the folder does not exist or is empty. Throws InputError when it is anything but a
/// study of `format` (study.json "format": "tumorvis-sample-study", "tumorvis-study") holding
/// only the files its study.json lists under "files" (a user's file is named in the message).
std::set<std::string> replaceableStudyFiles(const std::string& folder, const std::string& format);

/// Throws InputError naming study.json and the missing or malformed field.
StudyManifest readStudyManifest(const std::string& folder);

} // namespace tv
