#include "Rendering/ScreenSpace/ScreenSpacePasses.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tv {

namespace {

bool hasDepth(float d) { return std::isfinite(d); }

/// Fixed sample directions (golden-angle spiral): deterministic, well spread.
std::vector<glm::vec2> discOffsets(int count, double radius) {
  std::vector<glm::vec2> offsets;
  for (int i = 0; i < count; ++i) {
    const double r = radius * std::sqrt((i + 0.5) / count);
    const double a = i * 2.399963229728653;
    offsets.push_back(glm::vec2(float(r * std::cos(a)), float(r * std::sin(a))));
  }
  return offsets;
}

/// Separable Gaussian blur of the depth buffer; pixels without depth take no part.
std::vector<float> blurDepth(const RenderResult& image, double sigma) {
  const int w = image.width, h = image.height, radius = std::max(1, int(std::ceil(3 * sigma)));
  std::vector<float> kernel(std::size_t(2 * radius + 1));
  for (int i = -radius; i <= radius; ++i) kernel[std::size_t(i + radius)] = float(std::exp(-0.5 * i * i / (sigma * sigma)));
  std::vector<float> tmp(image.depth.size()), out(image.depth.size());
  auto pass = [&](const std::vector<float>& src, std::vector<float>& dst, bool horizontal) {
    tbb::parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        double sum = 0, weight = 0;
        for (int i = -radius; i <= radius; ++i) {
          const int xx = horizontal ? x + i : x, yy = horizontal ? y : y + i;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          const float d = src[image.index(xx, yy)];
          if (!hasDepth(d)) continue;
          sum += kernel[std::size_t(i + radius)] * d;
          weight += kernel[std::size_t(i + radius)];
        }
        dst[image.index(x, y)] = weight > 0 ? float(sum / weight) : RenderResult::noDepth();
      }
    });
  };
  pass(image.depth, tmp, true);
  pass(tmp, out, false);
  return out;
}

/// Depth range of the surfaces in the image, the scale depth differences are judged by.
float depthScale(const RenderResult& image) {
  float lo = INFINITY, hi = -INFINITY;
  for (float d : image.depth)
    if (hasDepth(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  return hi > lo ? hi - lo : 1.f;
}

} // namespace

std::vector<float> screenSpaceAmbientOcclusion(const RenderResult& image, const ScreenSpaceSettings& s, std::vector<glm::vec3>* bleed) {
  const int w = image.width, h = image.height;
  std::vector<float> ao(image.depth.size(), 1.f);
  if (bleed) bleed->assign(image.depth.size(), glm::vec3(0.f));
  const auto offsets = discOffsets(std::max(2, s.ssaoSamples / 2), s.ssaoRadiusPx);
  // A crease deeper than this (mm) counts fully; shallower ones in proportion.
  const float range = 0.05f * depthScale(image);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const float d = image.depth[image.index(x, y)];
      if (!hasDepth(d)) continue;
      float occlusion = 0.f;
      glm::vec3 bled(0.f);
      int pairs = 0;
      for (const glm::vec2& o : offsets) {
        const int xa = x + int(std::lround(o.x)), ya = y + int(std::lround(o.y));
        const int xb = x - int(std::lround(o.x)), yb = y - int(std::lround(o.y));
        if (xa < 0 || ya < 0 || xa >= w || ya >= h || xb < 0 || yb < 0 || xb >= w || yb >= h) continue;
        const float da = image.depth[image.index(xa, ya)], db = image.depth[image.index(xb, yb)];
        if (!hasDepth(da) || !hasDepth(db)) continue;
        ++pairs;
        const float crease = d - 0.5f * (da + db); // > 0: neighbours nearer than the centre
        // Range check: occluders far in front (another object) count less.
        const float nearness = std::max(std::abs(d - da), std::abs(d - db));
        const float falloff = nearness > 4.f * range ? 4.f * range / nearness : 1.f;
        const float amount = std::clamp(crease / range, 0.f, 1.f) * falloff;
        occlusion += amount;
        if (bleed && amount > 0.f)
          bled += amount * 0.5f * (glm::vec3(image.color[image.index(xa, ya)]) + glm::vec3(image.color[image.index(xb, yb)]));
      }
      if (pairs == 0) continue;
      ao[image.index(x, y)] = std::clamp(1.f - float(s.ssaoStrength) * occlusion / float(pairs), 0.f, 1.f);
      if (bleed) (*bleed)[image.index(x, y)] = bled / float(pairs);
    }
  });
  return ao;
}

void applySsao(RenderResult& image, const ScreenSpaceSettings& s) {
  std::vector<glm::vec3> bleed;
  const std::vector<float> ao = screenSpaceAmbientOcclusion(image, s, s.ssaoColorBleeding ? &bleed : nullptr);
  for (std::size_t n = 0; n < ao.size(); ++n) {
    glm::vec4& c = image.color[n];
    const glm::vec3 rgb = glm::vec3(c) * ao[n] + (s.ssaoColorBleeding ? 0.3f * bleed[n] * (1.f - ao[n]) : glm::vec3(0.f));
    c = glm::vec4(rgb, c.a);
  }
}

void applyDepthDarkening(RenderResult& image, const ScreenSpaceSettings& s) {
  if (s.depthDarkeningStrength == 0.0) return;
  const std::vector<float> blurred = blurDepth(image, s.depthDarkeningSigmaPx);
  // Full darkening for a pixel a quarter of the depth range behind its surroundings.
  const float scale = 0.25f * depthScale(image);
  for (std::size_t n = 0; n < image.depth.size(); ++n) {
    if (!hasDepth(image.depth[n]) || !hasDepth(blurred[n])) continue;
    const float delta = blurred[n] - image.depth[n];
    if (delta >= 0.f) continue; // in front of its surroundings: unchanged
    const float factor = std::clamp(1.f + float(s.depthDarkeningStrength) * delta / scale, 0.f, 1.f);
    image.color[n] = glm::vec4(glm::vec3(image.color[n]) * factor, image.color[n].a);
  }
}

void applyContours(RenderResult& image, const ScreenSpaceSettings& s) {
  const int w = image.width, h = image.height;
  const float scale = depthScale(image);
  float nearest = INFINITY;
  for (float d : image.depth)
    if (hasDepth(d)) nearest = std::min(nearest, d);
  const RenderResult source = image;
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const float d = source.depth[source.index(x, y)];
      // Thickness falls with distance: 2 px at the nearest surface, 1 px far away.
      const float here = hasDepth(d) ? d : INFINITY;
      const int thickness = hasDepth(d) && d < nearest + 0.5f * scale ? 2 : 1;
      bool silhouette = false, inner = false;
      for (int dy = -thickness; dy <= thickness && !silhouette; ++dy)
        for (int dx = -thickness; dx <= thickness; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          const float other = source.depth[source.index(xx, yy)];
          if (!hasDepth(d)) continue; // contours are drawn on the surface side only
          if (!hasDepth(other) || other - here > float(s.silhouetteThreshold) * scale) {
            silhouette = true;
            break;
          }
          if (std::abs(dx) <= 1 && std::abs(dy) <= 1 && other - here > float(s.innerContourThreshold) * scale) inner = true;
        }
      glm::vec4& c = image.color[image.index(x, y)];
      if (silhouette) c = glm::vec4(0.f, 0.f, 0.f, 1.f);
      else if (inner) c = glm::vec4(glm::mix(glm::vec3(c), glm::vec3(0.8f), 0.7f), c.a);
    }
  });
}

} // namespace tv
