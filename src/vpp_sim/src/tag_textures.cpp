#include "vpp_sim/tag_textures.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>

#include <cstdio>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "vpp_sim/mjcf_builder.h"

namespace vpp_sim {
namespace {

struct Family {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};
const Family kFamilies[] = {{"tag36h11", tag36h11_create, tag36h11_destroy},
                            {"tag25h9", tag25h9_create, tag25h9_destroy},
                            {"tag16h5", tag16h5_create, tag16h5_destroy}};

const Family& family(const std::string& name) {
  for (const Family& f : kFamilies) {
    if (name == f.name) return f;
  }
  throw std::runtime_error("no AprilTag family '" + name + "' (tag36h11, tag25h9, tag16h5)");
}

// Cells across a whole tag (white border included): 10 for 36h11, 8 for 16h5.
int totalCells(const std::string& name) {
  const Family& f = family(name);
  apriltag_family_t* fam = f.create();
  const int n = fam->total_width;
  f.destroy(fam);
  return n;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.12g", std::abs(v) < 1e-15 ? 0.0 : v);
  return buf;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// Mocap bodies need a mass though nothing here is simulated.
const char* kFixtureInertial =
    "      <inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-7 1e-7 1e-7\"/>\n";

std::string asset(const std::string& fam, int id) {
  const int texels = totalCells(fam) * kTagTexelsPerCell;
  const std::string name = tagTextureName(fam, id);
  return "    <texture name=\"" + name + "\" type=\"2d\" builtin=\"flat\" width=\"" + std::to_string(texels) +
         "\" height=\"" + std::to_string(texels) + "\" rgb1=\"1 0 1\"/>\n    <material name=\"" + name +
         "\" texture=\"" + name + "\" specular=\"0\" shininess=\"0\"/>\n";
}

constexpr double kPlateHalf = 0.000025;  // m: half a tag plate's thickness

// A tag plate: its frame's x is the tag image's right, y its up, z out of the object; its
// printed face is at `pos` + kPlateHalf along z, so callers put that face on the surface.
std::string plate(const std::string& fam, int id, double tag_size, const Eigen::Vector3d& pos,
                  const Eigen::Quaterniond& q) {
  const double half = tag_size / 2 * totalCells(fam) / (totalCells(fam) - 2);
  return "      <geom class=\"visual\" type=\"box\" material=\"" + tagTextureName(fam, id) + "\" pos=\"" +
         vec(pos) + "\" quat=\"" + quat(q) + "\" size=\"" + num(half) + " " + num(half) + " " +
         num(kPlateHalf) + "\"/>\n";
}

}  // namespace

std::string tagTextureName(const std::string& fam, int id) { return fam + "_id" + std::to_string(id); }

int paintTagTextures(mjModel* m) {
  int painted = 0;
  for (int t = 0; t < m->ntex; ++t) {
    const std::string name = m->names + m->name_texadr[t];
    const size_t at = name.rfind("_id");
    if (at == std::string::npos || name.rfind("tag", 0) != 0) continue;
    const Family& f = family(name.substr(0, at));
    const int id = std::stoi(name.substr(at + 3));
    std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> fam(f.create(), f.destroy);
    if (id < 0 || id >= static_cast<int>(fam->ncodes))
      throw std::runtime_error(name + ": the family has ids 0.." + std::to_string(fam->ncodes - 1));
    std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> img(apriltag_to_image(fam.get(), id),
                                                           image_u8_destroy);
    const int w = m->tex_width[t], cell = w / img->width;
    if (m->tex_height[t] != w || cell * img->width != w)
      throw std::runtime_error(name + ": texture size is not a whole number of cells");
    unsigned char* rgb = m->tex_rgb + m->tex_adr[t];  // a byte address in MuJoCo 2.2
    for (int r = 0; r < w; ++r) {
      for (int c = 0; c < w; ++c) {
        const unsigned char v = img->buf[(r / cell) * img->stride + c / cell];
        for (int k = 0; k < 3; ++k) rgb[3 * (r * w + c) + k] = v;
      }
    }
    ++painted;
  }
  return painted;
}

TagMjcf taggedCubeFaces(const vpp_world::TagSpec& tags, int cube, double proud) {
  TagMjcf out;
  for (int f = 0; f < vpp_world::kNumFaces; ++f) {
    const auto face = static_cast<vpp_world::CubeFace>(f);
    const Eigen::Isometry3d tag = vpp_world::objectTagFrame(tags.objectSize(cube), face);
    // The plate's frame from the tag's: image up = -y, out = -z.
    Eigen::Matrix3d p;
    p << tag.linear().col(0), -tag.linear().col(1), -tag.linear().col(2);
    const int id = tags.tagId(cube, face);
    out.worldbody += plate(tags.family, id, tags.tagSize(cube, face),
                           tag.translation() + (proud - kPlateHalf) * p.col(2), Eigen::Quaterniond(p));
    out.assets += asset(tags.family, id);
  }
  return out;
}

TagMjcf taggedCubeMjcf(const vpp_world::TagSpec& tags, const std::string& body, const Eigen::Vector3d& pos,
                       double yaw) {
  const double h = tags.cube_edge / 2;
  TagMjcf out = taggedCubeFaces(tags, 0, 0);
  std::ostringstream w;
  w << "    <body name=\"" << body << "\" mocap=\"true\" pos=\"" << vec(pos) << "\" quat=\""
    << quat(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))) << "\">\n"
    << kFixtureInertial << "      <geom class=\"visual\" type=\"box\" size=\""
    << vec(Eigen::Vector3d::Constant(h - 2 * kPlateHalf)) << "\" rgba=\"" << kTaggedCubeRgba
    << "\"/>\n"  // inside the tags' faces
    << out.worldbody << "    </body>\n";
  out.worldbody = w.str();
  out.assets.clear();  // the scene has them: its pool holds this cube too
  return out;
}

Eigen::Vector3d tagBoardCentre(const SceneInputs& scene) {
  const vpp_world::SpawnRegion& r = scene.scene.spawn_regions.at("table");
  // The board's printed face over the table by its 1 mm white plate, and 0.05 mm of air.
  return Eigen::Vector3d((r.x_min + r.x_max) / 2, (r.y_min + r.y_max) / 2,
                         r.z - scene.cube.edge / 2 + 0.0011);
}

TagMjcf tagBoardMjcf(const vpp_world::TagSpec& tags, const Eigen::Vector3d& centre) {
  const vpp_world::TagBoard& b = tags.board;
  TagMjcf out;
  std::ostringstream w;
  const double hx = (b.cols * b.pitch() + b.gap) / 2, hy = (b.rows * b.pitch() + b.gap) / 2;
  w << "    <body name=\"tag_board\" pos=\"" << vec(centre) << "\">\n"
    << kFixtureInertial
    // The white plate just below the tags' printed faces, which lie on the board frame's z = 0.
    << "      <geom class=\"visual\" type=\"box\" rgba=\"1 1 1 1\" pos=\"0 0 -0.00055\" size=\"" << num(hx)
    << " " << num(hy) << " 0.0005\"/>\n";
  for (int i = 0; i < b.count(); ++i) {
    const Eigen::Vector3d t = vpp_world::boardTagFrame(b, i).translation();
    // Board frame (y down the rows, z into the table) to the body's: y and z flip.
    w << plate(tags.family, b.first_id + i, b.tag_size, Eigen::Vector3d(t.x(), -t.y(), -kPlateHalf),
               Eigen::Quaterniond::Identity());
    out.assets += asset(tags.family, b.first_id + i);
  }
  w << "    </body>\n";
  out.worldbody = w.str();
  return out;
}

TagMjcf singleTagMjcf(const std::string& fam, int id, double tag_size, const Eigen::Vector3d& pos,
                      double yaw) {
  TagMjcf out;
  out.assets = asset(fam, id);
  out.worldbody = "    <body name=\"tag_" + std::to_string(id) + "\" mocap=\"true\" pos=\"" + vec(pos) +
                  "\" quat=\"" + quat(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))) +
                  "\">\n" + kFixtureInertial +
                  plate(fam, id, tag_size, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()) +
                  "    </body>\n";
  return out;
}

}  // namespace vpp_sim
