// part_models PARTS_YAML OUT_DIR: writes each part's ViSP .cao model and reference .obj mesh
// (OUT_DIR/<name>.cao, .obj) from config/parts.yaml (`make part-models`).
#include <fstream>
#include <iostream>

#include "vpp_world/config_error.h"
#include "vpp_world/part_model.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: part_models PARTS_YAML OUT_DIR\n";
    return 2;
  }
  try {
    const vpp_world::PartCatalogue cat = vpp_world::loadPartCatalogue(argv[1]);
    for (const auto& part : cat.parts) {
      for (const auto& [ext, text] : {std::pair<std::string, std::string>{".cao", vpp_world::caoModel(part)},
                                      {".obj", vpp_world::objMesh(part)}}) {
        const std::string path = std::string(argv[2]) + "/" + part.name + ext;
        std::ofstream out(path);
        out << text;
        if (!out) {
          std::cerr << "part_models: cannot write " << path << "\n";
          return 1;
        }
      }
      std::cout << part.name << ": " << part.surface.points.size() << " points, " << part.solids.size()
                << " solids, " << part.resting_faces.size() << " resting faces, volume " << part.volume * 1e6
                << " cm^3\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "part_models: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
