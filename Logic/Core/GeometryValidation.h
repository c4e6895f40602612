#pragma once
/// The one place that decides whether geometry read from a file is usable. Readers (DICOM
/// scanner, NIfTI reader) call these where they read a field, so bad input stops at the IO
/// boundary with InputError "FILE: FIELD: PROBLEM" — and ITK/VNL, which abort() on
/// non-finite matrices and spin in SVD on absurd ones, only ever see checked geometry.
#include "Core/Geometry.h"

#include <string>
#include <utility>

namespace tv {

/// Voxel spacing (mm) accepted: from 0.1 µm to 10 m.
constexpr double kMinSpacingMm = 1e-4;
constexpr double kMaxSpacingMm = 1e4;
/// Largest coordinate (mm) of an origin or position: 1 km. Beyond it single-precision
/// sample positions lose the voxel.
constexpr double kMaxCoordinateMm = 1e6;
/// Tolerance on unit length and orthogonality of direction vectors.
constexpr double kDirectionTolerance = 1e-3;

/// Throws unless `value` is finite and within [kMinSpacingMm, kMaxSpacingMm].
void checkSpacing(const std::string& subject, const std::string& field, double value);
/// Throws unless every component is finite and within ±kMaxCoordinateMm.
void checkPosition(const std::string& subject, const std::string& field, const glm::dvec3& position);
/// Throws unless `row` and `column` are finite, of unit length and orthogonal within
/// kDirectionTolerance; returns them exactly orthonormal (the column made perpendicular to
/// the row: a change below the tolerance).
std::pair<glm::dvec3, glm::dvec3> checkedDirections(const std::string& subject, const std::string& field, const glm::dvec3& row,
                                                    const glm::dvec3& column);
/// A whole grid: spacing, origin, and the direction matrix orthonormal within the tolerance
/// (the last guard before the geometry reaches ITK or the renderer).
void checkGeometry(const std::string& subject, const Geometry& geometry);

} // namespace tv
