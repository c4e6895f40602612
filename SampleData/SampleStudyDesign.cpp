#include "SampleStudyDesign.h"

#include "DeterministicRandom.h"

#include <cmath>

namespace tv::sample {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

glm::dvec3 gridCenter(const Geometry& g) { return g.centre(); }

/// A grid covering the same field of view as `reference`, with other spacing and tilt.
Geometry coveringGrid(const Geometry& reference, const glm::dvec3& spacing, double tiltAboutLeftRightDeg) {
  Geometry g;
  const glm::dvec3 fov = reference.extent() + reference.spacing;
  for (int a = 0; a < 3; ++a) g.size[std::size_t(a)] = std::size_t(std::lround(fov[a] / spacing[a]));
  g.spacing = spacing;
  const RigidTransform tilt = RigidTransform::fromEuler(glm::dvec3(tiltAboutLeftRightDeg * kDegree, 0, 0), glm::dvec3(0), glm::dvec3(0));
  g.direction = tilt.rotation * reference.direction;
  const glm::dvec3 half = glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5 * spacing;
  g.origin = gridCenter(reference) - g.direction * half;
  return g;
}

RigidTransform motion(const glm::dvec3& degrees, const glm::dvec3& translation, const glm::dvec3& center) {
  return RigidTransform::fromEuler(degrees * kDegree, center, translation);
}

} // namespace

SampleStudyDesign makeSampleStudyDesign(const Geometry& reference, std::uint64_t seed) {
  SampleStudyDesign d;
  d.seed = seed;
  // Seed 0 draws nothing: every value below is then the sample study's own.
  DeterministicRandom random(seed);
  const bool varied = seed != 0;
  auto around = [&](const glm::dvec3& value, double spread) {
    if (!varied) return value;
    glm::dvec3 v = value;
    for (int a = 0; a < 3; ++a) v[a] += random.uniform(-spread, spread); // one draw per axis, in order
    return v;
  };
  if (varied) {
    d.patientName = "Sample^Tumorvis^" + std::to_string(seed);
    d.patientId = "TV-SAMPLE-S" + std::to_string(seed);
    d.uidRoot = "tumorvis-sample-" + std::to_string(seed);
  }
  const glm::dvec3 center = gridCenter(reference);
  // Right frontal white matter of the Colin27 brain (LPS: negative x is the patient's right).
  const glm::dvec3 c = around(glm::dvec3(-28, -15, 22), 6.0);
  d.tumorCenter = c;
  const double scale = varied ? random.uniform(0.7, 1.3) : 1.0;        // tumor size
  const double irregularity = varied ? random.uniform(0.6, 1.6) : 1.0; // of the balls' surfaces
  const std::uint64_t shapeSeed = varied ? seed * 16 : 0;

  // Head motion between the sessions, and each series' own misregistration to its T1
  // (the angles drawn before the translation: a braced list is evaluated in order, function
  // arguments are not).
  auto drawnMotion = [&](const glm::dvec3& degrees, double degreeSpread, const glm::dvec3& translation, double mmSpread) {
    const glm::dvec3 angles = around(degrees, degreeSpread);
    return motion(angles, around(translation, mmSpread), center);
  };
  const RigidTransform headMotion = drawnMotion({2.0, -1.5, 3.0}, 2.0, {3.0, -2.0, 1.5}, 3.0);
  const std::array<RigidTransform, 2> t2ToT1 = {drawnMotion({1.0, 0.5, -1.5}, 1.0, {-2.0, 1.5, -1.0}, 2.0),
                                                drawnMotion({-1.2, 0.8, 2.0}, 1.0, {1.5, -2.5, 2.0}, 2.0)};
  const std::array<RigidTransform, 2> petToT1 = {drawnMotion({-1.0, 2.0, 1.0}, 1.0, {4.0, 3.0, -2.0}, 2.0),
                                                 drawnMotion({1.5, -1.0, -2.0}, 1.0, {-3.0, 2.0, 3.0}, 2.0)};
  const std::array<RigidTransform, 2> t1FromReference = {RigidTransform{}, headMotion};

  // 3 T protocols of a brain tumor follow-up: a post-gadolinium 3D MPRAGE T1 and a 2D
  // turbo spin echo T2, with the parameters a scanner writes for them.
  MrAcquisition mprage;
  mprage.scanningSequence = "GR\\IR";
  mprage.sequenceVariant = "SP\\MP";
  mprage.acquisitionType = "3D";
  mprage.sequenceName = "*tfl3d1";
  mprage.repetitionTimeMs = 2300;
  mprage.echoTimeMs = 2.98;
  mprage.inversionTimeMs = 900;
  mprage.flipAngleDeg = 9;
  mprage.echoTrainLength = 1;
  mprage.contrastAgent = "Gadobutrol";
  mprage.contrastIngredient = "GADOLINIUM";
  mprage.contrastVolumeMl = 7.5; // 0.1 ml/kg for the 75 kg patient
  MrAcquisition tse;
  tse.scanningSequence = "SE";
  tse.sequenceVariant = "SK\\SP\\OSP";
  tse.acquisitionType = "2D";
  tse.sequenceName = "*tse2d1_15";
  tse.repetitionTimeMs = 5000;
  tse.echoTimeMs = 100;
  tse.flipAngleDeg = 150;
  tse.echoTrainLength = 15;

  const Geometry t2Grid = coveringGrid(reference, {1.0, 1.0, 2.0}, 6.0);
  const Geometry petGrid = coveringGrid(reference, {2.0, 2.0, 2.0}, 0.0);

  for (int tp = 0; tp < 2; ++tp) {
    TimePointDesign& t = d.timePoints[std::size_t(tp)];
    t.name = tp == 0 ? "tp1" : "tp2";
    t.date = tp == 0 ? "20260105" : "20260406";
    const std::string suffix = tp == 0 ? " (baseline)" : " (follow-up)";
    t.series[MaskT1] = {"T1", "MR", "T1 MPRAGE" + suffix, 1, reference, t1FromReference[std::size_t(tp)], RigidTransform{}, mprage};
    t.series[MaskT2] = {"T2", "MR", "T2 TSE" + suffix, 2, t2Grid,
                        t1FromReference[std::size_t(tp)].then(t2ToT1[std::size_t(tp)]), t2ToT1[std::size_t(tp)], tse};
    t.series[MaskPet] = {"PET", "PT", "FET PET" + suffix, 3, petGrid,
                         t1FromReference[std::size_t(tp)].then(petToT1[std::size_t(tp)]), petToT1[std::size_t(tp)], MrAcquisition{}};
  }

  // Time point 1: the enhancing part pokes out of the edema toward the patient's right,
  // the PET uptake overlaps both partly, and a second PET focus lies apart.
  auto ball = [&](const glm::dvec3& offset, double radius, double irregular, std::uint64_t ballSeed) {
    return IrregularBall::create(c + scale * offset, scale * radius, irregularity * irregular, shapeSeed + ballSeed);
  };
  TumorShape t1{{ball(glm::dvec3(-8, 0, 0), 9.0, 0.15, 11)}, {}};
  TumorShape t2{{ball(glm::dvec3(3, 2, -1), 15.0, 0.2, 12)}, {}};
  TumorShape pet{{ball(glm::dvec3(-10, 7, 4), 8.0, 0.15, 13), ball(glm::dvec3(12, -8, 10), 4.0, 0.1, 14)}, {}};
  d.timePoints[0].shapes = {t1, t2, pet};

  // Time point 2: shrunk in places, grown in two places (and the PET focus apart grows).
  auto change = [&](TumorShape& shape, const std::string& mask, const std::string& kind, glm::dvec3 offset, double r) {
    const IrregularBall b = IrregularBall::create(c + scale * offset, scale * r, 0.0, 0);
    (kind == "growth" ? shape.added : shape.removed).push_back(b);
    d.changes.push_back({mask, kind, b.center, b.radius});
  };
  change(t1, "T1", "shrinkage", {-15, 0, 0}, 5.0);
  change(t1, "T1", "growth", {-4, -8, -3}, 5.0);
  change(t2, "T2", "growth", {17, 4, -2}, 7.0);
  change(t2, "T2", "growth", {0, 16, 5}, 6.0);
  change(t2, "T2", "shrinkage", {-2, -15, -4}, 6.0);
  change(pet, "PET", "shrinkage", {-15, 10, 6}, 5.0);
  change(pet, "PET", "growth", {12, -8, 10}, 5.5);
  d.timePoints[1].shapes = {t1, t2, pet};
  return d;
}

} // namespace tv::sample
