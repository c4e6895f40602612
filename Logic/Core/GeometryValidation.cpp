#include "Core/GeometryValidation.h"

#include "Core/Error.h"
#include "Core/NumberText.h"

#include <cmath>
#include <cstdio>

namespace tv {

namespace {

std::string vectorText(const glm::dvec3& v) { return "(" + shortNumber(v.x) + ", " + shortNumber(v.y) + ", " + shortNumber(v.z) + ")"; }

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

void checkSpacing(const std::string& subject, const std::string& field, double value) {
  if (!std::isfinite(value)) throw InputError(subject, field + ": spacing " + shortNumber(value) + " is not a finite number");
  if (value < kMinSpacingMm || value > kMaxSpacingMm)
    throw InputError(subject, field + ": spacing " + shortNumber(value) + " mm is outside " + shortNumber(kMinSpacingMm) + ".." +
                                  shortNumber(kMaxSpacingMm) + " mm");
}

void checkPosition(const std::string& subject, const std::string& field, const glm::dvec3& position) {
  if (!finite(position)) throw InputError(subject, field + ": position " + vectorText(position) + " is not finite");
  for (int a = 0; a < 3; ++a)
    if (std::abs(position[a]) > kMaxCoordinateMm)
      throw InputError(subject, field + ": position " + vectorText(position) + " is beyond " + shortNumber(kMaxCoordinateMm) + " mm");
}

std::pair<glm::dvec3, glm::dvec3> checkedDirections(const std::string& subject, const std::string& field, const glm::dvec3& row,
                                                    const glm::dvec3& column) {
  const std::string both = vectorText(row) + " " + vectorText(column);
  if (!finite(row) || !finite(column)) throw InputError(subject, field + ": direction " + both + " is not finite");
  if (std::abs(glm::length(row) - 1.0) > kDirectionTolerance || std::abs(glm::length(column) - 1.0) > kDirectionTolerance)
    throw InputError(subject, field + ": direction " + both + " is not of unit length");
  if (std::abs(glm::dot(row, column)) > kDirectionTolerance)
    throw InputError(subject, field + ": directions " + both + " are not orthogonal");
  const glm::dvec3 r = glm::normalize(row);
  return {r, glm::normalize(column - r * glm::dot(column, r))};
}

void checkGeometry(const std::string& subject, const Geometry& g) {
  const char* axes[3] = {"i", "j", "k"};
  for (int a = 0; a < 3; ++a) checkSpacing(subject, std::string("spacing along ") + axes[a], g.spacing[a]);
  checkPosition(subject, "origin", g.origin);
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 axis = g.direction[a];
    if (!finite(axis) || std::abs(glm::length(axis) - 1.0) > kDirectionTolerance)
      throw InputError(subject, std::string("direction of axis ") + axes[a] + " " + vectorText(axis) + " is not a unit vector");
    for (int b = a + 1; b < 3; ++b)
      if (std::abs(glm::dot(axis, g.direction[b])) > kDirectionTolerance)
        throw InputError(subject, std::string("directions of axes ") + axes[a] + " and " + axes[b] + " are not orthogonal");
  }
}

} // namespace tv
