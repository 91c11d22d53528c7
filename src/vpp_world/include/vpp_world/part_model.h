// Parts without markers, from config/parts.yaml: each part's solids (convex prisms and
// cylinders: what the simulator collides), its surface (what the tracker's .cao model and the
// reference mesh hold), its mass properties, its stable resting faces and its grasps. The
// scene builder, the model writer and perception read a part only through this.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace vpp_world {

// A convex solid of a part, in the part's frame.
struct PartSolid {
  enum class Kind { kConvexPrism, kCylinder } kind = Kind::kConvexPrism;
  std::vector<Eigen::Vector3d> vertices;       // kConvexPrism: its corners (bottom ring, then top)
  Eigen::Vector3d from{0, 0, 0}, to{0, 0, 0};  // kCylinder: its axis' ends
  double radius = 0;                           // kCylinder
};

// The part's surface as ViSP's .cao holds it: polygons (corners counter-clockwise seen from
// outside), cylinders (their axis' end points and radius) and circles (a cylinder's flat end).
struct PartSurface {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> polygons;  // indices into points
  // Beside each polygon: empty, or kDepthOnly for a facet of a cylinder (its side and ends as
  // polygons, which ViSP's dense depth needs and its moving edges must not follow).
  std::vector<std::string> polygon_names;
  struct Cylinder {
    int from, to;  // points on the axis
    double radius;
  };
  std::vector<Cylinder> cylinders;
  struct Circle {
    int centre, first, second;  // the centre and two more points of its plane
    double radius;
  };
  std::vector<Circle> circles;
};

// A face the part rests on, stably: its outward normal in the part's frame (pointing down
// when resting), and the part's pose on a plane, up to a turn about the plane's normal. A
// cylinder's side touches along a line: it rests there when its centre of mass is over that
// line (it may roll, as a real one does), tipping only over the line's ends.
struct RestingFace {
  Eigen::Vector3d normal;
  double com_height = 0;     // m: of the centre of mass above the plane
  double tip_angle = 0;      // rad: the least tilt that tips it over an edge
  double area = 0;           // m^2: of the support polygon
  int kind = 0;              // faces of one kind are alike (a cylinder's side facets): the same index
  double origin_height = 0;  // m: of the part's origin above the plane, resting on this face
  // The part's orientation resting on this face (the normal turned to world -z), yaw 0.
  Eigen::Quaterniond orientation() const;
};

struct PartGrasp {
  Eigen::Vector3d centre;       // part frame
  Eigen::Vector3d close_along;  // unit, part frame
  double width = 0;             // m: the part across there
};

struct PartSpec {
  std::string name;
  std::string shape;  // prism, cylinder, tee
  double mass = 0;
  std::array<double, 4> rgba{};
  std::vector<PartSolid> solids;
  PartSurface surface;
  std::vector<PartGrasp> grasps;
  // Mass properties in the part's frame.
  double volume = 0;
  Eigen::Vector3d com{0, 0, 0};
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the centre of mass
  std::vector<RestingFace> resting_faces;             // stable only, by kind
  Eigen::Vector3d half_extents{0, 0, 0};              // of its axis-aligned bounding box, about the origin
  // The rotations (part frame) that map its hull points onto themselves, the identity first: turns
  // about z by 2 pi k / n (n up to 12) and those after a half turn about x or y. A pose is known
  // only up to these.
  std::vector<Eigen::Matrix3d> symmetries;
  // Points sampled on the surface (cylinders as rings of kRingSegments): the hull's input.
  // `axes`: beside each point, the axis of the cylinder whose ring it is on (zero for a corner).
  std::vector<Eigen::Vector3d> hullPoints(std::vector<Eigen::Vector3d>* axes = nullptr) const;
  // Whether a point (part frame) is inside one of its solids.
  bool contains(const Eigen::Vector3d& p) const;
  // The signed distance of a point (part frame) to the union of its solids: negative inside;
  // exact outside a solid's faces and sides, a lower bound of the distance beyond its edges.
  double distance(const Eigen::Vector3d& p) const;
};

struct PartCatalogue {
  std::vector<PartSpec> parts;
  // Objects of no kind the cell is told of (parts.yaml's unknown_objects; grasps optional):
  // the simulator spawns them as parts, perception and the task never read them.
  std::vector<PartSpec> unknown_objects;
  int pool_copies = 0;              // of each part and unknown object in the simulator's pool
  double rolling_friction = 0.001;  // m: MuJoCo's, of a part on what it touches
  // m: kept from a seen part's solids beyond the clearance asked, for the error of its pose
  double pose_allowance = 0.003;
  const PartSpec* find(const std::string& name) const;  // a part (never an unknown object)
  // The simulator's pooled kinds: the parts, then the unknown objects.
  int pooledKinds() const { return static_cast<int>(parts.size() + unknown_objects.size()); }
  const PartSpec& pooled(int k) const {
    return k < static_cast<int>(parts.size()) ? parts[k] : unknown_objects[k - parts.size()];
  }
  const PartSpec* findPooled(const std::string& name) const;
};

constexpr int kRingSegments = 32;
constexpr const char* kDepthOnly = "depth_only";  // a cylinder's facets wherever it is made polygons
constexpr double kMinTipAngle = 0.17;  // rad (about 10 deg): a face tipped over by less is not a resting face

// Reads and validates config/parts.yaml; throws ConfigError naming the key at fault.
PartCatalogue loadPartCatalogue(const std::string& yaml_path);
// A part from its shape's parameters (what loadPartCatalogue does per entry, after parsing).
void completePart(PartSpec* part);

// ViSP's .cao text of the part's surface, and a Wavefront .obj of its triangulated surface.
std::string caoModel(const PartSpec& part);
std::string objMesh(const PartSpec& part);

// Convex pieces of a simple polygon (counter-clockwise): ear clipping, then triangles merged
// while they stay convex (Hertel-Mehlhorn); each piece counter-clockwise.
std::vector<std::vector<Eigen::Vector2d>> convexPieces(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace vpp_world
