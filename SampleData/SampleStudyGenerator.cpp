#include "SampleStudyGenerator.h"

#include "Core/Error.h"
#include "Core/ItkBridge.h"
#include "Core/PendingFolder.h"
#include "Core/Resampling.h"
#include "DeterministicRandom.h"
#include "IO/DicomAttributes.h"
#include "IO/DicomSeriesWriter.h"
#include "IO/DicomUid.h"
#include "Slicing/WindowPresets.h"
#include "IO/NiftiIO.h"
#include "IO/StudyManifest.h"
#include "SampleStudyDesign.h"
#include "SampleTruth.h"
#include "SyntheticContrast.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace tv::sample {

namespace {

const char* kStudyManifest = "study.json";

ImageF gaussianSmooth(const ImageF& image, double sigmaMm) {
  using ItkImage = itk::Image<float, 3>;
  auto filter = itk::SmoothingRecursiveGaussianImageFilter<ItkImage, ItkImage>::New();
  filter->SetInput(viewAsItk(image.geometry, image.voxels.data()));
  filter->SetSigma(sigmaMm);
  filter->Update();
  return fromItk<float>(filter->GetOutput());
}

/// The series' image and its mask, drawn from the anatomy and the analytic shapes.
struct SeriesContent {
  ImageF image;
  ImageU8 mask;
};

SeriesContent makeSeries(const ImageF& t1, const SampleStudyDesign& d, int tp, int s, std::uint64_t seed) {
  const TimePointDesign& t = d.timePoints[std::size_t(tp)];
  const SeriesDesign& series = t.series[std::size_t(s)];
  const RigidTransform toReference = series.fromReference.inverse();
  // ITK's resampler maps output points to input points: series world -> reference.
  SeriesContent out{resampleLinear(t1, series.grid, toReference), ImageU8(series.grid, 0)};
  const TumorShape& shape = t.shapes[std::size_t(s)];
  glm::dvec3 lo, hi;
  shape.bounds(lo, hi);
  const Geometry& g = series.grid;
  std::vector<double> level(g.voxelCount(), 1e9);
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) {
        const glm::dvec3 p = toReference.apply(g.indexToWorld(glm::dvec3(i, j, k)));
        if (glm::any(glm::lessThan(p, lo - 3.0)) || glm::any(glm::greaterThan(p, hi + 3.0))) continue;
        const std::size_t n = out.mask.index(i, j, k);
        level[n] = shape.level(p);
        out.mask.voxels[n] = shape.contains(p) ? 1 : 0;
      }
  DeterministicRandom random(seed);
  if (s == MaskT2) {
    for (std::size_t n = 0; n < out.image.voxels.size(); ++n) {
      const double signal = t2Signal(out.image.voxels[n], level[n]);
      out.image.voxels[n] = float(std::abs(signal + 20.0 * random.normal()));
    }
  } else if (s == MaskPet) {
    for (std::size_t n = 0; n < out.image.voxels.size(); ++n) out.image.voxels[n] = float(petSuv(out.image.voxels[n], level[n]));
    out.image = gaussianSmooth(out.image, 3.0); // PET resolution, about 7 mm FWHM
    const double elapsed = 1800.0; // injection to scan start, see SampleStudyDesign
    const double bqPerSuv = d.injectedDoseBq * std::exp(-std::log(2.0) * elapsed / d.halfLifeSeconds) / (d.patientWeightKg * 1000.0);
    for (float& v : out.image.voxels) {
      const double suv = std::max(0.0, double(v) * (1.0 + 0.05 * random.normal()) + 0.02 * random.normal());
      v = float(suv * bqPerSuv);
    }
  }
  return out;
}

DicomWriteOptions writeOptions(const SampleStudyDesign& d, int tp, int s) {
  const TimePointDesign& t = d.timePoints[std::size_t(tp)];
  const SeriesDesign& series = t.series[std::size_t(s)];
  DicomWriteOptions o;
  o.modality = series.modality;
  o.patientName = d.patientName;
  o.patientId = d.patientId;
  o.uidSeed = d.uidRoot + "/" + t.name + "/" + series.name;
  o.studyInstanceUid = uidFromSeed(d.uidRoot + "/" + t.name + "/study");
  o.frameOfReferenceUid = uidFromSeed(d.uidRoot + "/" + t.name + "/" + series.name + "/frame");
  o.studyDate = o.seriesDate = t.date;
  o.studyTime = "090000";
  o.studyDescription = "Brain tumor follow-up " + std::string(tp == 0 ? "baseline" : "follow-up");
  o.studyId = std::to_string(tp + 1);
  o.seriesDescription = series.description;
  o.seriesNumber = series.seriesNumber;
  o.fileNamePrefix = series.name + "_";
  o.bodyPartExamined = "BRAIN";
  o.manufacturer = "Tumorvis";
  o.manufacturerModelName = "Sample study generator";
  o.patientWeightKg = d.patientWeightKg;
  o.mr = series.mr;
  if (s == MaskT1) {
    o.seriesTime = "091000";
    o.rescale = DicomWriteOptions::Rescale::Identity; // ch2 values are integers: stored exactly
  } else if (s == MaskT2) {
    o.seriesTime = "092000";
    o.rescale = DicomWriteOptions::Rescale::Identity;
  } else {
    o.sopClassUid = "1.2.840.10008.5.1.4.1.1.128"; // PET Image Storage
    o.seriesTime = d.petSeriesTime;
    o.rescale = DicomWriteOptions::Rescale::PerSlice;
    o.pet.units = "BQML";
    o.pet.decayCorrection = "START";
    o.pet.correctedImage = "ATTN\\DECY\\SCAT";
    o.pet.radiopharmaceutical = "FET";
    o.pet.radiopharmaceuticalCode = "424708001";
    o.pet.radiopharmaceuticalMeaning = "Fluorethyltyrosin F^18^";
    o.pet.injectionDate = t.date;
    o.pet.injectionTime = d.injectionTime;
    o.pet.injectedDoseBq = d.injectedDoseBq;
    o.pet.halfLifeSeconds = d.halfLifeSeconds;
    o.pet.frameDurationSeconds = d.petFrameDurationSeconds;
  }
  return o;
}

std::string relative(int tp, const std::string& what) {
  return std::string(tp == 0 ? "tp1" : "tp2") + "/" + what;
}

void writeJson(const nlohmann::json& j, const fs::path& path) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw InputError(path.string(), "cannot write");
}

} // namespace

void generateSampleStudy(const std::string& outputFolder, const SampleStudyOptions& options, ProgressReporter& progress) {
  // Refuse before any work: only a folder holding nothing but a sample study's own files
  // is regenerated, and only those files are removed.
  const std::set<std::string> owned = replaceableStudyFiles(outputFolder, "tumorvis-sample-study");
  progress.step(0.0, "reading the Colin27 T1");
  const ImageF t1 = readNiftiFloat(options.t1Path);
  const SampleStudyDesign design = makeSampleStudyDesign(t1.geometry, options.seed);

  PendingFolder pending(outputFolder);
  const fs::path root = pending.temporaryPath();
  fs::create_directories(root / "masks");
  fs::create_directories(root / "truth");

  nlohmann::json manifest;
  manifest["format"] = "tumorvis-sample-study";
  manifest["version"] = 1;
  manifest["patient"] = {{"name", design.patientName}, {"id", design.patientId}};
  manifest["reference"] = {{"timepoint", "tp1"}, {"series", "T1"}};
  std::array<std::array<ImageU8, 3>, 2> masks;
  for (int tp = 0; tp < 2; ++tp) {
    const TimePointDesign& t = design.timePoints[std::size_t(tp)];
    nlohmann::json tpJson = {{"name", t.name}, {"date", t.date},
                             {"study_uid", uidFromSeed(design.uidRoot + "/" + t.name + "/study")}};
    for (int s = 0; s < 3; ++s) {
      const SeriesDesign& series = t.series[std::size_t(s)];
      progress.step((tp * 3 + s) / 7.0, "generating " + t.name + " " + series.name);
      SeriesContent content = makeSeries(t1, design, tp, s, 1000 + 100 * options.seed + std::uint64_t(tp * 10 + s));
      DicomWriteOptions o = writeOptions(design, tp, s);
      // The MR series carry a display window as scanners write one (the 2D views' default).
      if (s != MaskPet) {
        const ValueWindow w = windowPreset(s == MaskT1 ? "brain" : "t2", content.image, false);
        o.windowCenter = std::round(w.level());
        o.windowWidth = std::round(w.width());
      }
      writeDicomSeries(content.image, (root / relative(tp, series.name)).string(), o, progress);
      const std::string maskFile = "masks/" + t.name + "_" + series.name + ".nii.gz";
      writeNifti(content.mask, (root / maskFile).string());
      masks[std::size_t(tp)][std::size_t(s)] = std::move(content.mask);
      tpJson["series"][series.name] = {{"folder", relative(tp, series.name)},
                                       {"uid", uidFromSeed(o.uidSeed + "/series")},
                                       {"modality", series.modality},
                                       {"description", series.description},
                                       {"mask", maskFile}};
    }
    manifest["timepoints"].push_back(tpJson);
  }

  if (!options.brainPath.empty()) {
    // The brain of the reference T1: ch2bet's non-zero voxels, moved with the T1 onto the
    // reference series' grid (nearest neighbour, as masks are).
    const ImageF bet = readNiftiFloat(options.brainPath);
    if (bet.geometry.size != t1.geometry.size || glm::length(bet.geometry.spacing - t1.geometry.spacing) > 1e-6)
      throw InputError(options.brainPath, "the brain-extracted T1 is not on the T1's grid");
    ImageU8 brain(bet.geometry, 0);
    for (std::size_t n = 0; n < brain.voxels.size(); ++n) brain.voxels[n] = bet.voxels[n] > 0 ? 1 : 0;
    brain.geometry = t1.geometry;
    const SeriesDesign& reference = design.timePoints[0].series[MaskT1];
    writeNifti(resampleNearest(brain, reference.grid, reference.fromReference.inverse()), (root / "masks/tp1_brain.nii.gz").string());
    manifest["brain_mask"] = "masks/tp1_brain.nii.gz";
  }
  progress.step(6.0 / 7.0, "computing the truth");
  nlohmann::json truth = computeSampleTruth(design, masks, t1.geometry, root);
  writeJson(truth, root / "truth.json");
  // The generator's own files, so that a later run replaces exactly these and nothing a
  // user added (see filesOfReplaceableSampleStudy).
  nlohmann::json files = nlohmann::json::array({kStudyManifest});
  for (const std::string& entry : listFolderEntries(root.string()))
    if (!fs::is_directory(root / entry)) files.push_back(entry);
  manifest["files"] = files;
  writeJson(manifest, root / kStudyManifest);
  const auto kept = pending.commit(owned);
  progress.step(1.0, kept ? "done; files added during the run were kept in " + *kept : "done");
}

} // namespace tv::sample
