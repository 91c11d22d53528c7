// PickPlaceSequence's looks for a cube that slipped out of the fingers in transit: from
// above where it fell, then from the side (vpp_task/README.md, docs/design.md#vpp_task).
#include <algorithm>
#include <cmath>

#include "format.h"
#include "vpp_task/sequence.h"

namespace vpp_task {

using detail::format;

namespace {
// m: a cube slipping out this near the place's target (in x and y) is looked for over it too.
constexpr double kNearThePlace = 0.3;
}  // namespace

ObjectFace PickPlaceSequence::lookForDropped(const std::string& what,
                                             const std::vector<Eigen::Vector3d>& placed,
                                             const Eigen::Vector3d* near) {
  const std::optional<Eigen::Vector3d> before = last_seen_;
  const ObjectFace face = look(what, placed, near);
  // A face whose cube would be below the floor is a wrong pose (a corner hidden, a mirrored
  // solution of an oblique face), not a cube.
  if (face.centre().z() < config_.edge / 2 - 0.01) {
    last_seen_ = before;
    throw NoObjectSeen(what + format(": a face seen puts the cube %.0f mm below the floor",
                                     (config_.edge / 2 - face.centre().z()) * 1e3));
  }
  return face;
}

// A cube that slipped out beside the table's view from q_ob (onto the shelf, into the bowl,
// past the table's edge) is looked for with the camera as high, above where the fingers lost
// it and then further on the way the arm was going: a cube let go in transit flies on before
// it lands. Where the arm cannot reach that high, it looks from 10 and then 20 cm lower. Then
// from the side (lookFromTheSide): far out, no look straight down is within reach, and
// beside the shelf its boards hide the floor from above.
ObjectFace PickPlaceSequence::lookWhereDropped(const std::string& dropped,
                                               const std::vector<Eigen::Vector3d>& placed) {
  Eigen::Vector3d on = dropped_at_ - transit_from_;
  on.z() = 0;
  const bool moving = on.norm() > 0.05;
  if (moving) on.normalize();
  std::string why = "not seen again from q_ob";
  std::vector<Eigen::Vector3d> points;
  for (const double ahead : {0.0, 0.2, 0.4}) {
    if (ahead > 0 && !moving) break;
    const std::string where =
        ahead > 0 ? format("%.0f cm further on", ahead * 100) : "above where it slipped out";
    const Eigen::Vector3d point = dropped_at_ + ahead * on;
    points.push_back(point);
    std::string unreachable;
    const Eigen::Isometry3d ob = tool_.tipPose(config_.q_observe);
    for (const double lower : {0.0, 0.1, 0.2}) {
      const Eigen::Vector3d camera(point.x(), point.y(),
                                   (ob * config_.camera_in_tool).translation().z() - lower);
      const LookView view = viewFrom(camera, -Eigen::Vector3d::UnitZ(), 90);
      const Eigen::Vector3d& at = view.tools[0].translation();
      ports_.feedback("detect", format("looking from (%.2f, ", at.x()) + format("%.2f, ", at.y()) +
                                    format("%.2f), ", at.z()) + where);
      unreachable = moveToView(view, "to look where it slipped out");
      if (!unreachable.empty()) continue;
      try {
        return lookForDropped("look where it slipped out", placed, nullptr);
      } catch (const NoObjectSeen&) {
        why += ", nor from " + where + (lower > 0 ? format(" (%.0f cm lower)", lower * 100) : "");
      } catch (const TaskFailure& f) {
        why += std::string(", ") + f.what();
      }
      break;
    }
    if (!unreachable.empty()) why += ", " + unreachable;
  }
  // Slipped out near the place (put down early, or bounced off it): from above the target,
  // the camera as high as the arm reaches there (where the final look, 15 cm above, has only
  // the target's 7 cm around it in view).
  if ((dropped_at_ - cube_target_).head<2>().norm() < kNearThePlace) {
    for (const double h : {0.30, 0.25, 0.20, 0.15}) {
      ports_.feedback("detect", format("looking from %.0f cm above the place", h * 100));
      if (!moveToView(viewFrom(cube_target_ + Eigen::Vector3d(0, 0, h), -Eigen::Vector3d::UnitZ(), 90),
                      "to look at the place")
               .empty())
        continue;
      try {
        return lookForDropped("look at the place", placed, nullptr);
      } catch (const NoObjectSeen&) {
        why += format(", nor from %.0f cm above the place", h * 100);
      } catch (const TaskFailure& f) {
        why += std::string(", ") + f.what();
      }
      break;
    }
  }
  points.resize(std::min<size_t>(points.size(), 2));  // a side look sees 25 cm around its aim
  try {
    return lookFromTheSide(points, placed, &why);
  } catch (const NoObjectSeen&) {
    throw TaskFailure(Outcome::kObjectDropped, dropped + "; " + why);
  }
}

// Aimed at the floor and each surface below the points (the highest first), from
// side_look_distance: the first views within reach that the scene does not hide the aim
// from, at most two an aim and six in all. Floor under a board or the table top is hidden
// from every view; the aim is the open floor nearest it instead, where a cube that came off
// that surface's edge lies. A cube seen there, as far as 0.6 m off, is looked at again from
// 0.3 m (its pose is then within a few millimetres, not centimetres).
ObjectFace PickPlaceSequence::lookFromTheSide(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<Eigen::Vector3d>& placed, std::string* why) {
  constexpr int kLooks = 6;
  std::vector<Eigen::Vector3d> aims;
  const auto aimAt = [&](const Eigen::Vector3d& aim) {
    for (const Eigen::Vector3d& a : aims)
      if ((a - aim).norm() < config_.edge) return;
    aims.push_back(aim);
  };
  for (const Eigen::Vector3d& point : points) {
    const std::vector<double> heights = config_.scene.restHeightsUnder(point.head<2>(), config_.edge);
    for (auto h = heights.rbegin(); h != heights.rend(); ++h) {
      if (*h >= point.z() - config_.edge) continue;
      const bool floor = h + 1 == heights.rend();  // restHeightsUnder's lowest
      const std::optional<Eigen::Vector2d> xy =
          floor ? config_.scene.nearestOpenFloor(point.head<2>(), config_.edge) : point.head<2>().eval();
      if (xy) aimAt(Eigen::Vector3d(xy->x(), xy->y(), *h));
    }
  }
  // A cube leaning on a rim shows an unhidden face from some sides only: the fewer the aims,
  // the more views each.
  const int per_aim = std::max<int>(2, (kLooks + aims.size() - 1) / std::max<size_t>(aims.size(), 1));
  int looks = 0, out_of_reach = 0, hidden = 0;
  for (const Eigen::Vector3d& aim : aims) {
    int here = 0;
    const Eigen::Vector3d top = aim + Eigen::Vector3d(0, 0, config_.edge / 2 + 0.001);  // of a cube there
    for (const LookView& v : viewsOf(aim, config_.side_look_distance, false)) {
      if (here >= per_aim || looks >= kLooks) break;
      if (!config_.scene.hiding((v.tools[0] * config_.camera_in_tool).translation(), top).empty()) {
        ++hidden;
        continue;
      }
      ports_.feedback("detect", format("looking from the side at (%.2f, ", aim.x()) +
                                    format("%.2f, %.2f), ", aim.y(), aim.z()) +
                                    format("%.0f deg down", v.down));
      if (!moveToView(v, "to look from the side").empty()) {
        ++out_of_reach;
        continue;
      }
      ++here, ++looks;
      ObjectFace face;
      try {
        face = lookForDropped("look from the side", placed, nullptr);
      } catch (const NoObjectSeen&) {
        continue;
      }
      return lookCloser(face, placed);
    }
    if (here > 0)
      *why += format(", nor from the side at (%.2f, ", aim.x()) + format("%.2f, %.2f)", aim.y(), aim.z()) +
              (here > 1 ? format(" (%.0f views)", here) : "");
  }
  if (out_of_reach > 0) *why += format(", %.0f side views out of reach", out_of_reach);
  if (hidden > 0) *why += format(", %.0f side views hidden by the scene", hidden);
  throw NoObjectSeen(*why);
}

ObjectFace PickPlaceSequence::lookCloser(const ObjectFace& seen, const std::vector<Eigen::Vector3d>& placed) {
  constexpr double kCloser = 0.3;  // m
  const Eigen::Vector3d c = seen.centre();
  for (const LookView& v : viewsOf(c, kCloser, true)) {
    ports_.feedback("detect", format("looking closer at (%.2f, ", c.x()) +
                                  format("%.2f, %.2f), ", c.y(), c.z()) + format("%.0f deg down", v.down));
    if (!moveToView(v, "to look closer").empty()) continue;
    try {
      const ObjectFace face = lookForDropped("look closer", placed, &c);
      if ((face.centre() - c).norm() < 2 * config_.edge) return face;
    } catch (const NoObjectSeen&) {
    }
    break;  // the far look stands
  }
  last_seen_ = c;
  return seen;
}

// Straight down (with `from_above`), then 60 and 45 deg down from the robot's side,
// straight toward its base and turned 35 deg to either side.
std::vector<PickPlaceSequence::LookView> PickPlaceSequence::viewsOf(const Eigen::Vector3d& aim,
                                                                    double distance, bool from_above) const {
  std::vector<LookView> views;
  const double toward_base = std::atan2(-aim.y(), -aim.x());
  if (from_above)
    views.push_back(viewFrom(aim + distance * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(), 90));
  for (const double down : {60.0, 45.0}) {
    for (const double turn : {0.0, 35.0, -35.0}) {
      const double el = down * M_PI / 180, az = toward_base + turn * M_PI / 180;
      const Eigen::Vector3d back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      views.push_back(viewFrom(aim + distance * back, -back, down));
    }
  }
  return views;
}

// The tool turned about the view as q_ob's is (as near as the view allows), then a quarter
// turn either way and a half turn: where the wrist cannot take one, it may take another.
PickPlaceSequence::LookView PickPlaceSequence::viewFrom(const Eigen::Vector3d& camera,
                                                        const Eigen::Vector3d& view, double down) const {
  const Eigen::Matrix3d ob = tool_.tipPose(config_.q_observe).linear();
  Eigen::Vector3d x = ob.col(0) - view * view.dot(ob.col(0));
  if (x.norm() < 1e-3) x = ob.col(1) - view * view.dot(ob.col(1));
  x.normalize();
  LookView v{down, {}};
  for (const double spin : {0.0, M_PI / 2, -M_PI / 2, M_PI}) {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.linear().col(0) = Eigen::AngleAxisd(spin, view) * x;
    tool.linear().col(1) = view.cross(tool.linear().col(0));
    tool.linear().col(2) = view;
    tool.translation() = camera - tool.linear() * config_.camera_in_tool.translation();
    v.tools.push_back(tool);
  }
  return v;
}

std::string PickPlaceSequence::moveToView(const LookView& view, const std::string& what) {
  std::string why;
  for (const Eigen::Isometry3d& tool : view.tools) {
    try {
      ports_.moveTool(tool, 0, what);
      return "";
    } catch (const ArmFailure&) {
      throw;
    } catch (const TaskFailure& f) {
      if (why.empty()) why = f.what();
    }
  }
  return why;
}

}  // namespace vpp_task
