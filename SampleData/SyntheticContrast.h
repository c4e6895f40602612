#pragma once
/// Synthetic contrasts derived from the real T1 intensity of Colin27 (uint8 range: CSF
/// about 20-40, grey matter 60-85, white matter 100-120, fat and scalp above 140).
namespace tv::sample {

/// T2-weighted signal: CSF bright, white matter darker than grey matter; edema (where
/// `edemaLevel` < 1, the tumor-shape level) brightens toward CSF-like signal.
double t2Signal(double t1Value, double edemaLevel);

/// FET-PET uptake as SUV: low in white matter, a little higher in grey matter, tumor
/// uptake where `uptakeLevel` < 1.
double petSuv(double t1Value, double uptakeLevel);

} // namespace tv::sample
