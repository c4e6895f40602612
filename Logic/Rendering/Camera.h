#pragma once
/// Perspective pinhole camera in LPS world millimetres.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace tv {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, 1.0}; ///< unit length
};

struct Camera {
  glm::dvec3 eye{0.0, -500.0, 0.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 0.0, 1.0};
  double verticalFieldOfViewDeg = 30.0;

  /// Orbit around `center`: azimuth about the superior (+z) axis, elevation toward it, in
  /// degrees; (0, 0) looks at the face (from anterior, -y in LPS) with superior up.
  static Camera orbit(const glm::dvec3& center, double distanceMm, double azimuthDeg, double elevationDeg,
                      double verticalFieldOfViewDeg = 30.0);

  /// The ray through the centre of pixel (x, y) of a width x height image (y down).
  Ray rayThroughPixel(double x, double y, int width, int height) const;
  /// The camera basis for one image size, so per-pixel rays cost a few multiply-adds.
  struct PixelRays {
    glm::dvec3 eye, forward, right, up;
    double tanHalf, aspect;
    int width, height;
    Ray operator()(double x, double y) const {
      const double u = (2.0 * (x + 0.5) / width - 1.0) * tanHalf * aspect;
      const double v = (1.0 - 2.0 * (y + 0.5) / height) * tanHalf;
      return Ray{eye, glm::normalize(forward + right * u + up * v)};
    }
    /// Pixels [x0, x1) x [y0, y1) whose rays may meet the convex hull of `points`: the hull's
    /// projection, widened by a pixel against rounding; the whole image when a point is not
    /// in front of the eye (a projection would not bound the hull then).
    struct Rect {
      int x0, y0, x1, y1;
      bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
    };
    template <typename Points>
    Rect bounds(const Points& points) const {
      double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
      for (const glm::dvec3& p : points) {
        const glm::dvec3 d = p - eye;
        const double z = glm::dot(d, forward);
        if (!(z > 1e-9 * glm::length(d))) return {0, 0, width, height};
        const double u = glm::dot(d, right) / z, v = glm::dot(d, up) / z;
        const double x = (u / (tanHalf * aspect) + 1.0) * 0.5 * width - 0.5, y = (1.0 - v / tanHalf) * 0.5 * height - 0.5;
        xLo = std::min(xLo, x);
        xHi = std::max(xHi, x);
        yLo = std::min(yLo, y);
        yHi = std::max(yHi, y);
      }
      auto clampTo = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
      return {clampTo(std::floor(xLo) - 1, width), clampTo(std::floor(yLo) - 1, height), clampTo(std::ceil(xHi) + 2, width),
              clampTo(std::ceil(yHi) + 2, height)};
    }
  };
  PixelRays pixelRays(int width, int height) const;
  glm::dvec3 forward() const { return glm::normalize(target - eye); }
  glm::dvec3 right() const { return glm::normalize(glm::cross(forward(), up)); }
  glm::dvec3 trueUp() const { return glm::cross(right(), forward()); }
};

} // namespace tv
