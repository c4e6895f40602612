#include "Registration/RigidRegistration.h"

#include "Core/Error.h"
#include "Core/ItkBridge.h"

#include <itkBSplineInterpolateImageFunction.h>
#include <itkCenteredTransformInitializer.h>
#include <itkCommand.h>
#include <itkImageMaskSpatialObject.h>
#include <itkImageRegistrationMethodv4.h>
#include <itkMattesMutualInformationImageToImageMetricv4.h>
#include <itkRegistrationParameterScalesFromPhysicalShift.h>
#include <itkRegularStepGradientDescentOptimizerv4.h>
#include <itkSmoothingRecursiveGaussianImageFilter.h>
#include <itkVersorRigid3DTransform.h>

#include <chrono>
#include <cmath>
#include <sstream>

namespace tv {

namespace {

using ItkImage = itk::Image<float, 3>;
using Transform = itk::VersorRigid3DTransform<double>;
using Optimizer = itk::RegularStepGradientDescentOptimizerv4<double>;
using Metric = itk::MattesMutualInformationImageToImageMetricv4<ItkImage, ItkImage>;
using Registration = itk::ImageRegistrationMethodv4<ItkImage, ItkImage, Transform>;

/// World-space axis-aligned box of an image grid.
void worldBox(const Geometry& g, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(1e300);
  hi = glm::dvec3(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 ijk((c & 1) ? double(g.size[0]) - 0.5 : -0.5, (c & 2) ? double(g.size[1]) - 0.5 : -0.5,
                         (c & 4) ? double(g.size[2]) - 0.5 : -0.5);
    const glm::dvec3 p = g.indexToWorld(ijk);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

double boxVolume(const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 e = glm::max(hi - lo, glm::dvec3(0.0));
  return e.x * e.y * e.z;
}

/// Appends the summary of a finished pyramid level to the result.
void recordLevel(RigidRegistrationResult& result, const Optimizer& optimizer, unsigned level) {
  std::ostringstream line;
  line << "level " << level << ": " << optimizer.GetCurrentIteration() << " iterations, metric "
       << optimizer.GetCurrentMetricValue() << ", " << optimizer.GetStopConditionDescription();
  result.log.push_back(line.str());
  result.iterations += unsigned(optimizer.GetCurrentIteration());
}

/// Progress and cancellation from the optimizer's iterations.
class IterationObserver : public itk::Command {
public:
  using Self = IterationObserver;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self);
  Optimizer* optimizer = nullptr;
  ProgressReporter* progress = nullptr;
  unsigned level = 0, levels = 1, iterationsPerLevel = 1;
  bool cancelled = false;
  void Execute(itk::Object* caller, const itk::EventObject& event) override { Execute((const itk::Object*)caller, event); }
  void Execute(const itk::Object*, const itk::EventObject& event) override {
    if (!itk::IterationEvent().CheckEvent(&event)) return;
    if (progress->cancelRequested()) {
      cancelled = true;
      optimizer->StopOptimization();
      return;
    }
    const double fraction = (level + std::min(1.0, double(optimizer->GetCurrentIteration()) / iterationsPerLevel)) / levels;
    progress->report(fraction, "registering (level " + std::to_string(level + 1) + "/" + std::to_string(levels) + ")");
  }
};

} // namespace

RigidRegistrationResult registerRigid(const ImageF& fixed, const ImageF& moving, const RigidRegistrationSettings& s,
                                      ProgressReporter& progress, const ImageU8* fixedMask) {
  const auto start = std::chrono::steady_clock::now();
  if (fixed.empty() || moving.empty()) throw InputError("registration", "an input image is empty");
  if (s.shrinkFactors.size() != s.smoothingSigmasMm.size() || s.shrinkFactors.empty())
    throw InputError("registration", "shrink factors and smoothing sigmas must have the same, non-zero, length");
  glm::dvec3 flo, fhi, mlo, mhi;
  worldBox(fixed.geometry, flo, fhi);
  worldBox(moving.geometry, mlo, mhi);
  const double overlap = boxVolume(glm::max(flo, mlo), glm::min(fhi, mhi));
  const double smaller = std::min(boxVolume(flo, fhi), boxVolume(mlo, mhi));
  if (overlap < s.minimumOverlapFraction * smaller) {
    std::ostringstream why;
    why.precision(3);
    why << "images do not overlap in space (" << 100.0 * overlap / smaller << "% of the smaller field of view, at least "
        << 100.0 * s.minimumOverlapFraction << "% needed): not the same patient position or frame of reference";
    throw InputError("registration", why.str());
  }

  ItkImage::Pointer fixedItk = viewAsItk(fixed.geometry, fixed.voxels.data());
  if (s.fixedResolutionMatchingMm > 0) {
    auto smooth = itk::SmoothingRecursiveGaussianImageFilter<ItkImage, ItkImage>::New();
    smooth->SetInput(fixedItk);
    smooth->SetSigma(s.fixedResolutionMatchingMm);
    smooth->Update();
    fixedItk = smooth->GetOutput();
    fixedItk->DisconnectPipeline();
  }
  const ItkImage::Pointer movingItk = viewAsItk(moving.geometry, moving.voxels.data());

  auto initial = Transform::New();
  auto initializer = itk::CenteredTransformInitializer<Transform, ItkImage, ItkImage>::New();
  initializer->SetTransform(initial);
  initializer->SetFixedImage(fixedItk);
  initializer->SetMovingImage(movingItk);
  initializer->GeometryOn();
  initializer->InitializeTransform();

  auto metric = Metric::New();
  metric->SetNumberOfHistogramBins(s.histogramBins);
  metric->SetUseMovingImageGradientFilter(false);
  metric->SetUseFixedImageGradientFilter(false);
  if (s.bsplineMovingInterpolation)
    metric->SetMovingInterpolator(itk::BSplineInterpolateImageFunction<ItkImage, double>::New());
  itk::ImageMaskSpatialObject<3>::Pointer maskObject;
  itk::Image<unsigned char, 3>::Pointer maskItk;
  if (fixedMask) {
    if (!fixedMask->geometry.sameGrid(fixed.geometry, 1e-4)) throw InputError("registration", "fixed mask grid differs from the fixed image");
    maskItk = viewAsItk(fixedMask->geometry, fixedMask->voxels.data());
    maskObject = itk::ImageMaskSpatialObject<3>::New();
    maskObject->SetImage(maskItk);
    maskObject->Update();
    metric->SetFixedImageMask(maskObject);
  }

  auto optimizer = Optimizer::New();
  optimizer->SetLearningRate(s.learningRate);
  optimizer->SetMinimumStepLength(s.minimumStepLength);
  optimizer->SetRelaxationFactor(s.relaxationFactor);
  optimizer->SetNumberOfIterations(s.iterationsPerLevel);
  optimizer->SetGradientMagnitudeTolerance(1e-8);
  optimizer->SetReturnBestParametersAndValue(true);
  auto scales = itk::RegistrationParameterScalesFromPhysicalShift<Metric>::New();
  scales->SetMetric(metric);
  optimizer->SetScalesEstimator(scales);
  optimizer->SetDoEstimateLearningRateOnce(false);
  optimizer->SetDoEstimateLearningRateAtEachIteration(false);

  auto registration = Registration::New();
  registration->SetFixedImage(fixedItk);
  registration->SetMovingImage(movingItk);
  registration->SetMetric(metric);
  registration->SetOptimizer(optimizer);
  registration->SetInitialTransform(initial);
  registration->InPlaceOn();
  const unsigned levels = unsigned(s.shrinkFactors.size());
  Registration::ShrinkFactorsArrayType shrink(levels);
  Registration::SmoothingSigmasArrayType sigmas(levels);
  Registration::MetricSamplingPercentageArrayType percentages(levels);
  for (unsigned l = 0; l < levels; ++l) {
    shrink[l] = s.shrinkFactors[l];
    sigmas[l] = s.smoothingSigmasMm[l];
    double voxels = 1;
    for (int a = 0; a < 3; ++a) voxels *= std::max(1.0, std::floor(double(fixed.geometry.size[std::size_t(a)]) / s.shrinkFactors[l]));
    percentages[l] = std::min(1.0, double(s.samplesPerLevel) / voxels);
  }
  registration->SetNumberOfLevels(levels);
  registration->SetShrinkFactorsPerLevel(shrink);
  registration->SetSmoothingSigmasPerLevel(sigmas);
  registration->SmoothingSigmasAreSpecifiedInPhysicalUnitsOn();
  registration->SetMetricSamplingStrategy(Registration::MetricSamplingStrategyEnum::RANDOM);
  registration->SetMetricSamplingPercentagePerLevel(percentages);
  registration->MetricSamplingReinitializeSeed(int(s.randomSeed));

  auto observer = IterationObserver::New();
  observer->optimizer = optimizer;
  observer->progress = &progress;
  observer->levels = levels;
  observer->iterationsPerLevel = s.iterationsPerLevel;
  optimizer->AddObserver(itk::IterationEvent(), observer);

  RigidRegistrationResult result;
  // Run level by level through the multi-resolution event, to log each level.
  class LevelObserver : public itk::Command {
  public:
    using Self = LevelObserver;
    using Pointer = itk::SmartPointer<Self>;
    itkNewMacro(Self);
    Registration* registration = nullptr;
    Optimizer* optimizer = nullptr;
    IterationObserver* iterations = nullptr;
    RigidRegistrationResult* result = nullptr;
    void Execute(itk::Object* caller, const itk::EventObject& event) override { Execute((const itk::Object*)caller, event); }
    void Execute(const itk::Object*, const itk::EventObject&) override {
      const unsigned level = registration->GetCurrentLevel();
      if (level > 0) recordLevel(*result, *optimizer, level);
      iterations->level = level;
      if (iterations->cancelled) optimizer->StopOptimization();
    }
  };
  auto levelObserver = LevelObserver::New();
  levelObserver->registration = registration;
  levelObserver->optimizer = optimizer;
  levelObserver->iterations = observer;
  levelObserver->result = &result;
  registration->AddObserver(itk::MultiResolutionIterationEvent(), levelObserver);

  try {
    registration->Update();
  } catch (const itk::ExceptionObject& e) {
    if (observer->cancelled) throw Cancelled();
    throw InputError("registration", std::string("metric cannot be evaluated (") + e.GetDescription() + ")");
  }
  if (observer->cancelled || progress.cancelRequested()) throw Cancelled();
  recordLevel(result, *optimizer, levels);
  result.metricValue = optimizer->GetCurrentMetricValue();
  // Mattes MI is negative; near zero means the images share no information where they meet.
  if (!std::isfinite(result.metricValue) || result.metricValue > -1e-3)
    throw InputError("registration", "no mutual information between the images at the end (metric " +
                                         std::to_string(result.metricValue) + "): refusing to report a transform");

  result.fixedToMoving = rigidTransformOf(*registration->GetTransform());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.step(1.0, "registering");
  return result;
}

TargetRegistrationError targetRegistrationError(const RigidTransform& estimate, const RigidTransform& truth,
                                                const std::vector<glm::dvec3>& points) {
  TargetRegistrationError e;
  for (const glm::dvec3& p : points) {
    const double d = glm::length(estimate.apply(p) - truth.apply(p));
    e.mean += d;
    e.max = std::max(e.max, d);
  }
  if (!points.empty()) e.mean /= double(points.size());
  return e;
}

} // namespace tv
