#include "IO/DicomSegWriter.h"

#include "Core/Error.h"
#include "Core/PendingFile.h"
#include "IO/DicomCodecs.h"
#include "IO/DicomUid.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmfg/fgderimg.h>
#include <dcmtk/dcmfg/fgfracon.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmiod/iodreferences.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace tv {

namespace {

std::string decimal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", std::abs(v) < 1e-9 ? 0.0 : v); // DS: at most 16 characters
  return text;
}

void check(const OFCondition& status, const std::string& path, const std::string& what) {
  if (status.bad()) throw InputError(path, "cannot write DICOM SEG: " + what + " (" + std::string(status.text()) + ")");
}

DcmSegTypes::E_SegmentAlgoType algorithmType(const std::string& name) {
  if (name == "MANUAL") return DcmSegTypes::SAT_MANUAL;
  if (name == "SEMIAUTOMATIC") return DcmSegTypes::SAT_SEMIAUTOMATIC;
  return DcmSegTypes::SAT_AUTOMATIC;
}

/// DCMTK 3.6.7 packs each BINARY frame without its last rows x columns % 8 pixels (they come
/// out 0), so frames whose pixel count is not a multiple of 8 are packed again here, as PS3.5
/// 8.1.1 wants: one bit per pixel, little-endian bit order, frames back to back without padding
/// between them, in the order they were added.
void repackBinaryPixels(const DicomSegDocument& document, DcmDataset& dataset, const std::string& path) {
  const std::size_t frameSize = std::size_t(document.rows) * std::size_t(document.columns);
  const std::size_t bits = frameSize * document.frames.size();
  std::vector<Uint8> packed((bits + 7) / 8 + ((bits + 7) / 8) % 2, 0); // even length
  std::size_t bit = 0;
  for (const DicomSegFrame& f : document.frames)
    for (std::size_t p = 0; p < frameSize; ++p, ++bit)
      if (f.pixels[p]) packed[bit / 8] = Uint8(packed[bit / 8] | (1u << (bit % 8)));
  check(dataset.putAndInsertUint8Array(DCM_PixelData, packed.data(), packed.size()), path, "pixel data");
}

} // namespace

DicomSegDocument segDocumentFor(const DicomSeries& reference) {
  DicomSegDocument document;
  const Geometry& g = reference.geometry;
  document.rows = int(g.size[1]);
  document.columns = int(g.size[0]);
  document.rowDirection = g.direction[0];
  document.columnDirection = g.direction[1];
  document.pixelSpacing = glm::dvec2(g.spacing.x, g.spacing.y);
  document.sliceThickness = g.spacing.z;
  if (reference.slices.empty()) throw InputError(reference.uid, "series has no slices");
  document.sourceImagePath = reference.slices.front().path;
  document.referencedSeriesUid = reference.seriesInstanceUid;
  document.referencedSopClassUid = reference.sopClassUid;
  for (const auto& s : reference.slices)
    if (!s.sopInstanceUid.empty() &&
        std::find(document.referencedInstanceUids.begin(), document.referencedInstanceUids.end(), s.sopInstanceUid) ==
            document.referencedInstanceUids.end())
      document.referencedInstanceUids.push_back(s.sopInstanceUid);
  document.uidSeed = reference.seriesInstanceUid;
  return document;
}

void addMaskFrames(DicomSegDocument& document, int segment, const ImageU8& mask, const DicomSeries& reference) {
  const Geometry& g = reference.geometry;
  if (!mask.geometry.sameGrid(g, 1e-3))
    throw InputError("", "mask grid differs from the reference series' grid (" + describe(mask.geometry) + " vs " +
                             describe(g) + ")");
  const std::size_t sliceSize = g.size[0] * g.size[1];
  for (std::size_t k = 0; k < g.size[2]; ++k) {
    const auto begin = mask.voxels.begin() + long(k * sliceSize);
    if (std::none_of(begin, begin + long(sliceSize), [](std::uint8_t v) { return v != 0; })) continue;
    DicomSegFrame frame;
    frame.segment = segment;
    frame.position = reference.slices[k].position;
    frame.sourceInstanceUid = reference.slices[k].sopInstanceUid;
    frame.pixels.assign(begin, begin + long(sliceSize));
    document.frames.push_back(std::move(frame));
  }
}

void writeDicomSeg(const DicomSegDocument& document, const std::string& path) {
  registerDicomCodecs();
  if (document.rows <= 0 || document.columns <= 0 || document.rows > 65535 || document.columns > 65535)
    throw InputError(path, "cannot write DICOM SEG: frame size " + std::to_string(document.rows) + " x " +
                               std::to_string(document.columns));
  if (document.segments.empty()) throw InputError(path, "cannot write DICOM SEG: no segment");
  if (document.frames.empty()) throw InputError(path, "cannot write DICOM SEG: every segment is empty (no frame)");
  PendingFile output(path);

  IODGeneralEquipmentModule::EquipmentInfo equipment("Tumorvis", "tumorvis", "1", "Tumorvis");
  // ContentCreatorName is a PN: "Tumorvis^" (family name only), not the retired form without "^".
  ContentIdentificationMacro content("1", "TUMORVIS", "Tumor masks from Tumorvis", "Tumorvis^");
  DcmSegmentation* created = nullptr;
  const auto rows = Uint16(document.rows), columns = Uint16(document.columns);
  if (document.fractional)
    check(DcmSegmentation::createFractionalSegmentation(created, rows, columns, DcmSegTypes::SFT_PROBABILITY,
                                                        Uint16(document.maxFractionalValue), equipment, content),
          path, "create");
  else
    check(DcmSegmentation::createBinarySegmentation(created, rows, columns, equipment, content), path, "create");
  std::unique_ptr<DcmSegmentation> seg(created);

  // Patient, study and frame of reference come from the source images: the SEG must share them.
  if (!document.sourceImagePath.empty())
    check(seg->importFromSourceImage(document.sourceImagePath.c_str()), path, "import from " + document.sourceImagePath);
  const std::string seed = document.uidSeed + "|seg|" + document.seriesDescription + "|" +
                           std::to_string(document.frames.size()) + "|" + std::to_string(document.segments.size());
  check(seg->getSeries().setSeriesInstanceUID(uidFromSeed(seed + "|series").c_str()), path, "series UID");
  check(seg->getSeries().setSeriesNumber(std::to_string(document.seriesNumber).c_str()), path, "series number");
  check(seg->getSeries().setSeriesDescription(document.seriesDescription.c_str()), path, "series description");
  check(seg->getSOPCommon().setSOPInstanceUID(uidFromSeed(seed + "|instance").c_str()), path, "instance UID");

  if (!document.referencedSeriesUid.empty()) {
    IODReferences references;
    std::string patientId, studyUid;
    {
      OFString value;
      seg->getPatient().getPatientID(value);
      patientId = value.c_str();
      seg->getStudy().getStudyInstanceUID(value);
      studyUid = value.c_str();
    }
    for (const auto& uid : document.referencedInstanceUids)
      references.add(new IODImageReference(patientId.c_str(), studyUid.c_str(), document.referencedSeriesUid.c_str(),
                                           uid.c_str(), document.referencedSopClassUid.c_str()));
    seg->getCommonInstanceReference().addReferences(references, studyUid.c_str());
  }

  FGPixelMeasures measures;
  check(measures.setPixelSpacing((decimal(document.pixelSpacing.y) + "\\" + decimal(document.pixelSpacing.x)).c_str()),
        path, "pixel spacing");
  check(measures.setSliceThickness(decimal(document.sliceThickness).c_str()), path, "slice thickness");
  check(measures.setSpacingBetweenSlices(decimal(document.sliceThickness).c_str()), path, "spacing between slices");
  check(seg->addForAllFrames(measures), path, "pixel measures");
  const glm::dvec3 r = document.rowDirection, c = document.columnDirection;
  std::unique_ptr<FGPlaneOrientationPatient> orientation(FGPlaneOrientationPatient::createMinimal(
      decimal(r.x).c_str(), decimal(r.y).c_str(), decimal(r.z).c_str(), decimal(c.x).c_str(), decimal(c.y).c_str(),
      decimal(c.z).c_str()));
  if (!orientation) throw InputError(path, "cannot write DICOM SEG: orientation");
  check(seg->addForAllFrames(*orientation), path, "plane orientation");

  for (const auto& s : document.segments) {
    DcmSegment* raw = nullptr;
    // SNOMED CT: category "Morphologically Altered Structure", type "Neoplasm" (CID 7150/7151).
    check(DcmSegment::create(raw, s.label.c_str(), CodeSequenceMacro("49755003", "SCT", "Morphologically Altered Structure"),
                             CodeSequenceMacro("108369006", "SCT", "Neoplasm"), algorithmType(s.algorithmType),
                             s.algorithmType == "MANUAL" ? "" : s.algorithmName.c_str()),
          path, "segment " + s.label);
    std::unique_ptr<DcmSegment> segment(raw);
    double L = 0, a = 0, b = 0;
    IODCIELabUtil::rgb2DicomLab(L, a, b, s.rgb.x, s.rgb.y, s.rgb.z);
    check(segment->setRecommendedDisplayCIELabValue(Uint16(std::lround(L)), Uint16(std::lround(a)), Uint16(std::lround(b))),
          path, "colour of " + s.label);
    Uint16 number = 0;
    check(seg->addSegment(segment.get(), number), path, "segment " + s.label);
    segment.release(); // owned by the segmentation now
  }

  // Dimensions: segment, then position along the slice normal (its rank among the frames' planes).
  const std::string dimensionUid = uidFromSeed(seed + "|dimensions");
  check(seg->getDimensions().addDimensionIndex(DCM_ReferencedSegmentNumber, dimensionUid.c_str(),
                                               DCM_SegmentIdentificationSequence, "ReferencedSegmentNumber"),
        path, "dimension");
  check(seg->getDimensions().addDimensionIndex(DCM_ImagePositionPatient, dimensionUid.c_str(), DCM_PlanePositionSequence,
                                               "ImagePositionPatient"),
        path, "dimension");
  const glm::dvec3 normal = glm::normalize(glm::cross(r, c));
  std::vector<double> planes;
  for (const auto& f : document.frames) planes.push_back(std::round(glm::dot(f.position, normal) * 1e4) / 1e4);
  std::vector<double> sortedPlanes = planes;
  std::sort(sortedPlanes.begin(), sortedPlanes.end());
  sortedPlanes.erase(std::unique(sortedPlanes.begin(), sortedPlanes.end()), sortedPlanes.end());

  const std::size_t frameSize = std::size_t(document.rows) * std::size_t(document.columns);
  for (std::size_t i = 0; i < document.frames.size(); ++i) {
    const DicomSegFrame& f = document.frames[i];
    if (f.segment < 1 || f.segment > int(document.segments.size()))
      throw InputError(path, "cannot write DICOM SEG: frame " + std::to_string(i + 1) + " names segment " +
                                 std::to_string(f.segment));
    if (f.pixels.size() != frameSize)
      throw InputError(path, "cannot write DICOM SEG: frame " + std::to_string(i + 1) + " has " +
                                 std::to_string(f.pixels.size()) + " pixels, not rows x columns");
    std::unique_ptr<FGPlanePosPatient> position(
        FGPlanePosPatient::createMinimal(decimal(f.position.x).c_str(), decimal(f.position.y).c_str(), decimal(f.position.z).c_str()));
    FGFrameContent frameContent;
    const auto rank = std::lower_bound(sortedPlanes.begin(), sortedPlanes.end(), planes[i]) - sortedPlanes.begin();
    check(frameContent.setDimensionIndexValues(Uint32(f.segment), 0), path, "dimension index");
    check(frameContent.setDimensionIndexValues(Uint32(rank + 1), 1), path, "dimension index");
    OFVector<FGBase*> perFrame;
    perFrame.push_back(position.get());
    perFrame.push_back(&frameContent);
    std::unique_ptr<FGDerivationImage> derivation;
    if (!f.sourceInstanceUid.empty()) {
      OFVector<ImageSOPInstanceReferenceMacro> sources(1);
      sources[0].setReferencedSOPClassUID(document.referencedSopClassUid.c_str());
      sources[0].setReferencedSOPInstanceUID(f.sourceInstanceUid.c_str());
      derivation.reset(DcmSegmentation::createDerivationImageFG(sources, "Tumor mask on the source image's grid"));
      if (derivation) perFrame.push_back(derivation.get());
    }
    std::vector<std::uint8_t> pixels = f.pixels; // DCMTK takes a non-const buffer (and copies it)
    check(seg->addFrame(pixels.data(), Uint16(f.segment), perFrame), path, "frame " + std::to_string(i + 1));
  }
  DcmFileFormat file;
  check(seg->writeDataset(*file.getDataset()), path, "dataset");
  if (!document.fractional && frameSize % 8 != 0) repackBinaryPixels(document, *file.getDataset(), path);
  check(file.saveFile(output.temporaryPath().c_str(), EXS_LittleEndianExplicit), path, "save");
  output.commit();
}

} // namespace tv
