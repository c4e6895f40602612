// Table 5.1 of the thesis on this machine, and the sh-materials gallery images.
//   build/Testing/Benchmarks/tv_shmaterials_table [--repeat N] [--size PX] [--only 128]
//   build/Testing/Benchmarks/tv_shmaterials_table --gallery docs/images/gallery
// Per data set (Colin27 resampled to 128^3 and 256^2 x 128, and the full ch2) and setting
// (shadows, + scattering, + bleeding): the projection time (the first frame's sh-materials
// pass: Lmi, materials, scattering) and the frame time of later frames (nothing rebuilt),
// medians of N runs, at PX x PX pixels (400 as in the thesis).
#include "Core/Resampling.h"
#include "IO/NiftiIO.h"
#include "IO/PngIO.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/VolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace tv;

namespace {

ImageF resampled(const ImageF& in, std::size_t nx, std::size_t ny, std::size_t nz) {
  Geometry g = in.geometry;
  const std::array<std::size_t, 3> n{nx, ny, nz};
  for (int a = 0; a < 3; ++a) g.spacing[a] = in.geometry.spacing[a] * double(in.geometry.size[a] - 1) / double(n[a] - 1);
  g.size = n;
  return resampleLinear(in, g, RigidTransform{});
}

TransferFunction skinWithMaterials() {
  TransferFunction tf = TransferFunction::load("t1-skin");
  tf.materials = {TransferFunction::Material{0, 1e9, "lambert", {}, "skin1"}};
  return tf;
}

RenderRequest request(const ImageF& v, int px) {
  RenderRequest r;
  r.volume = &v;
  r.model = IlluminationModel::ShMaterials;
  r.transferFunction = skinWithMaterials();
  r.camera = framingCamera(v.geometry, 30, 10);
  r.width = r.height = px;
  r.lights = {RenderLight{}};
  r.lights[0].azimuthDeg = -40;
  r.lights[0].elevationDeg = 30;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

void save(const RenderResult& result, const std::string& path) {
  RgbImage image;
  image.width = result.width;
  image.height = result.height;
  image.rgb = toSrgb8(result, glm::vec3(0.f));
  writePng(image, path);
  std::printf("wrote %s\n", path.c_str());
}

/// A red wall beside a white ball on a white floor: the wall's colour bleeds onto the ball.
/// Air is 100, red 0, white 200, so each surface's trilinear transition classifies as its
/// own colour (0..100 red, 100..200 white).
ImageF bleedingScene() {
  Geometry g;
  g.size = {96, 64, 64};
  ImageF v(g, 100.f);
  for (std::size_t k = 0; k < 64; ++k)
    for (std::size_t j = 0; j < 64; ++j)
      for (std::size_t i = 0; i < 96; ++i) {
        const bool floor = k < 8, redWall = i >= 52 && i < 60 && k < 56 && j >= 8 && j < 56;
        const bool whiteBall = std::hypot(double(i) - 34, double(j) - 32, double(k) - 26) < 16;
        v.at(i, j, k) = redWall ? 0.f : (floor || whiteBall) ? 200.f : 100.f;
      }
  return v;
}

int gallery(const std::string& folder, const ImageF& head) {
  {
    RenderRequest r = request(head, 400);
    r.shMaterials.scattering = true;
    r.camera = framingCamera(head.geometry, 20, 5);
    EffectGraph graph;
    save(renderVolume(r, graph), folder + "/sh-materials-skin.png");
    r.shMaterials.scattering = false;
    r.shMaterials.probe = 2; // studio
    r.transferFunction.materials = {TransferFunction::Material{0, 1e9, "phong", {{"exponent", 4}}, ""}};
    save(renderVolume(r, graph), folder + "/sh-materials-probe.png");
  }
  {
    const ImageF scene = bleedingScene();
    RenderRequest r = request(scene, 400);
    r.transferFunction = TransferFunction{};
    r.transferFunction.color = {{0, glm::dvec3(0.9, 0.1, 0.05)}, {50, glm::dvec3(0.9, 0.1, 0.05)}, {150, glm::dvec3(1)}};
    r.transferFunction.opacity = {{0, 1.0}, {40, 1.0}, {50, 0.0}, {150, 0.0}, {160, 1.0}};
    r.camera = framingCamera(scene.geometry, -60, 60); // from above: the floor between the ball and the wall
    r.shMaterials.bleeding = true;
    r.shMaterials.resolutionScale = 0.5;
    r.shMaterials.chromaBands = 4;
    r.shMaterials.probe = 1; // sky
    r.phong.ambient = 0.4;
    EffectGraph graph;
    save(renderVolume(r, graph), folder + "/sh-materials-bleeding.png");
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  int repeat = 5, px = 400;
  std::string only, galleryFolder;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--size")) px = std::max(8, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
    else if (!std::strcmp(argv[i], "--gallery")) galleryFolder = argv[i + 1];
  }
  const ImageF full = readNiftiFloat(TUMORVIS_CH2_PATH);
  if (!galleryFolder.empty()) return gallery(galleryFolder, full);
  struct Set {
    std::string name;
    ImageF volume;
  };
  std::vector<Set> sets;
  if (only.empty() || only == "128") sets.push_back({"128^3", resampled(full, 128, 128, 128)});
  if (only.empty() || only == "256") sets.push_back({"256^2 x 128", resampled(full, 256, 256, 128)});
  if (only.empty() || only == "full") sets.push_back({"ch2 181 x 217 x 181", full});
  std::printf("| data set | shadows | + scattering | + bleeding |\n|---|---|---|---|\n");
  for (const Set& set : sets) {
    std::string row = "| " + set.name + " |";
    for (int config = 0; config < 3; ++config) {
      std::vector<double> projection, frame;
      for (int run = 0; run < repeat; ++run) {
        RenderRequest r = request(set.volume, px);
        r.shMaterials.scattering = config >= 1;
        r.shMaterials.bleeding = config >= 2;
        // A new graph: the first frame projects (its sh-materials pass; the TF table, bricks
        // and gradients are the auxiliary pass), the second rebuilds nothing.
        EffectGraph graph;
        const RenderResult built = renderVolume(r, graph);
        projection.push_back(built.passMs.count("sh-materials") ? built.passMs.at("sh-materials") : 0.0);
        const auto start = std::chrono::steady_clock::now();
        renderVolume(r, graph);
        frame.push_back(ms(start));
      }
      char cell[96];
      std::snprintf(cell, sizeof cell, " %.2f s / %.1f fps |", median(projection) / 1000.0, 1000.0 / median(frame));
      row += cell;
      std::fflush(stdout);
    }
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  }
  return 0;
}
