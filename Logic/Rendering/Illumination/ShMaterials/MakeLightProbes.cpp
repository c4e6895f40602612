/// Writes the procedural light probes into a folder (Resources/LightProbes/ in the source
/// tree): `tv_make_light_probes FOLDER`. Run once when proceduralProbe changes; the PNGs are
/// committed so nothing is generated at build or run time.
#include "Core/Error.h"
#include "IO/PngIO.h"
#include "Rendering/Illumination/ShMaterials/LightProbe.h"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tv_make_light_probes FOLDER\n";
    return 2;
  }
  try {
    for (const std::string& name : tv::proceduralProbeNames()) {
      tv::RgbImage image;
      image.width = 256;
      image.height = 128;
      image.rgb = tv::proceduralProbeImage(name, image.width, image.height);
      tv::writePng(image, std::string(argv[1]) + "/" + name + ".png");
    }
  } catch (const tv::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
