#pragma once
/// The fixed design of the sample study: one synthetic patient, two time points, per time
/// point a T1, T2 and PET series with known grids and known rigid misregistrations, and
/// analytic tumor shapes (T1 contrast-enhancing, T2 edema, PET uptake). Everything the
/// generator writes and everything truth.json states follows from this design.
#include "Core/Geometry.h"
#include "Core/RigidTransform.h"
#include "IO/DicomAcquisition.h"
#include "TumorShape.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tv::sample {

enum Mask { MaskT1 = 0, MaskT2 = 1, MaskPet = 2 };
inline const char* maskName(int m) { return m == MaskT1 ? "T1" : m == MaskT2 ? "T2" : "PET"; }

struct SeriesDesign {
  std::string name;        ///< "T1", "T2", "PET"
  std::string modality;    ///< "MR", "PT"
  std::string description;
  int seriesNumber = 0;
  Geometry grid;           ///< the series' own voxel grid (LPS)
  /// Maps anatomical reference points (time-point-1 T1 space) to this series' world
  /// points: the fixed->moving transform a registration to the reference should find.
  RigidTransform fromReference;
  /// The same to the T1 of its own time point.
  RigidTransform fromOwnT1;
  /// The sequence an MR series claims (what an importer classifies T1/T2 by); unused for PET.
  MrAcquisition mr;
};

struct ShapeChange {
  std::string mask;     ///< "T1", "T2", "PET"
  std::string kind;     ///< "growth" or "shrinkage"
  glm::dvec3 center{0.0};
  double radius = 0;
};

struct TimePointDesign {
  std::string name;     ///< "tp1", "tp2"
  std::string date;     ///< DICOM DA
  std::array<SeriesDesign, 3> series; ///< T1, T2, PET
  std::array<TumorShape, 3> shapes;   ///< T1, T2, PET masks in reference space
  std::array<int, 3> designedComponents{{1, 1, 2}};
};

struct SampleStudyDesign {
  std::uint64_t seed = 0;
  std::string patientName = "Sample^Tumorvis";
  std::string patientId = "TV-SAMPLE-0001";
  std::string uidRoot = "tumorvis-sample"; ///< every UID of the study derives from it
  std::array<TimePointDesign, 2> timePoints;
  std::vector<ShapeChange> changes; ///< from time point 1 to 2
  glm::dvec3 tumorCenter{0.0};
  // PET acquisition facts (F-18 FET), from which SUV follows analytically.
  double injectedDoseBq = 185e6;
  double halfLifeSeconds = 6586.2;
  double patientWeightKg = 75.0;
  std::string injectionTime = "092000";
  std::string petSeriesTime = "095000"; ///< 30 min after injection
  double petFrameDurationSeconds = 600; ///< one static 10 min frame (30-40 min after injection)
};

/// The design for a reference T1 grid (the ch2 grid). Seed 0 is the sample study; any other
/// seed is another synthetic patient: the tumor's position (within a few cm of the right
/// frontal white matter), size (0.7-1.3 times), irregularity, the head motion between the
/// sessions and each series' misregistration all drawn from the seed, and its own patient
/// name, ID and UIDs.
SampleStudyDesign makeSampleStudyDesign(const Geometry& referenceGrid, std::uint64_t seed = 0);

} // namespace tv::sample
