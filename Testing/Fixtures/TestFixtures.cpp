#include "TestFixtures.h"

#include "Core/Error.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace tv::test {

TempFolder::TempFolder() {
  std::string pattern = (fs::temp_directory_path() / "tumorvis-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempFolder::~TempFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

ImageF makeVolume(const Geometry& g, const std::function<float(std::size_t, std::size_t, std::size_t)>& value) {
  ImageF image(g);
  for (std::size_t k = 0; k < g.size[2]; ++k)
    for (std::size_t j = 0; j < g.size[1]; ++j)
      for (std::size_t i = 0; i < g.size[0]; ++i) image.at(i, j, k) = value(i, j, k);
  return image;
}

Geometry makeGeometry(std::size_t nx, std::size_t ny, std::size_t nz, glm::dvec3 spacing, glm::dvec3 origin,
                      glm::dmat3 direction) {
  Geometry g;
  g.size = {nx, ny, nz};
  g.spacing = spacing;
  g.origin = origin;
  g.direction = direction;
  return g;
}

glm::dmat3 rotation(double degrees, glm::dvec3 axis) {
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
  axis = glm::normalize(axis);
  const double x = axis.x, y = axis.y, z = axis.z;
  // Rodrigues; glm matrices are column-major.
  return glm::dmat3(glm::dvec3(c + x * x * (1 - c), y * x * (1 - c) + z * s, z * x * (1 - c) - y * s),
                    glm::dvec3(x * y * (1 - c) - z * s, c + y * y * (1 - c), z * y * (1 - c) + x * s),
                    glm::dvec3(x * z * (1 - c) + y * s, y * z * (1 - c) - x * s, c + z * z * (1 - c)));
}

CommandResult runCommand(const std::string& command) {
  const TempFolder folder;
  const std::string out = folder / "out", err = folder / "err";
  const int raw = std::system((command + " >" + out + " 2>" + err).c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::size_t lineCount(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

std::string inputErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace tv::test
