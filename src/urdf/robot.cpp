#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <sstream>

#include "urdf_robot.hpp"

namespace flatarm::urdf {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Keeps urdfdom's messages (it logs through console_bridge) instead of printing them, so the
/// caller reports one message of its own with urdfdom's reason in it.
class CaptureLog : public console_bridge::OutputHandler {
 public:
  CaptureLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~CaptureLog() override { console_bridge::useOutputHandler(previous_); }
  CaptureLog(const CaptureLog&) = delete;
  CaptureLog& operator=(const CaptureLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const noexcept { return first_error_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string first_error_;
};

/// A rigid transform: x_parent = R x_child + p.
struct Transform {
  Matrix3d R{Matrix3d::Identity()};
  Vector3d p{Vector3d::Zero()};
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
};

Transform to_transform(const ::urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Transform t;
  t.R = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.p = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

bool is_moving(int type) { return type != ::urdf::Joint::FIXED; }

const char* type_name(int type) {
  switch (type) {
    case ::urdf::Joint::REVOLUTE: return "revolute";
    case ::urdf::Joint::CONTINUOUS: return "continuous";
    case ::urdf::Joint::PRISMATIC: return "prismatic";
    case ::urdf::Joint::FLOATING: return "floating";
    case ::urdf::Joint::PLANAR: return "planar";
    case ::urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

/// True when the subtree below `link` has a joint that is not fixed.
bool has_moving_joint(const ::urdf::Link& link) {
  for (const auto& j : link.child_joints)
    if (is_moving(j->type)) return true;
  for (const auto& c : link.child_links)
    if (has_moving_joint(*c)) return true;
  return false;
}

/// Adds a rigid body (mass m, centre c, inertia Ic about c; all in the body frame) to `acc`.
void add_inertia(chain::LinkInertia<double>& acc, double m, const Vector3d& c, const Matrix3d& Ic) {
  const double M = acc.mass + m;
  if (!(M > 0)) {
    acc.inertia += Ic;
    return;
  }
  const Vector3d com = (acc.mass * acc.com + m * c) / M;
  auto shift = [](double mass, const Vector3d& d) {
    return Matrix3d(mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
  };
  acc.inertia = acc.inertia + shift(acc.mass, acc.com - com) + Ic + shift(m, c - com);
  acc.com = com;
  acc.mass = M;
}

/// Adds `link`'s inertial, `to_body` taking its frame to the body's.
void merge_link(const ::urdf::Link& link, const Transform& to_body, chain::LinkInertia<double>& body) {
  if (!link.inertial) return;
  const ::urdf::Inertial& in = *link.inertial;
  const Transform t = to_body * to_transform(in.origin);
  Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  add_inertia(body, in.mass, t.p, t.R * I * t.R.transpose());
}

/// Merges `link` and its whole (fixed) subtree into the body.
void merge_subtree(const ::urdf::Link& link, const Transform& to_body, chain::LinkInertia<double>& body) {
  merge_link(link, to_body, body);
  for (const auto& j : link.child_joints) {
    for (const auto& c : link.child_links)
      if (c->name == j->child_link_name)
        merge_subtree(*c, to_body * to_transform(j->parent_to_joint_origin_transform), body);
  }
}

const ::urdf::Link* child_of(const ::urdf::Link& link, const ::urdf::Joint& joint) {
  for (const auto& c : link.child_links)
    if (c->name == joint.child_link_name) return c.get();
  return nullptr;
}

bool walk(const ::urdf::ModelInterface& model, std::string_view source, Robot& robot, std::string& error) {
  const ::urdf::Link* link = model.getRoot().get();
  if (link == nullptr) {
    error = std::string(source) + ": the URDF has no root link";
    return false;
  }
  robot.root = link->name;
  Transform to_body;           // the current link's frame in the current body's frame
  ChainJoint* body = nullptr;  // null while still on the root (links fixed to it do not move)
  while (true) {
    if (body != nullptr) merge_link(*link, to_body, body->link);
    const ::urdf::Joint* next = nullptr;
    for (const auto& j : link->child_joints) {
      const ::urdf::Link* child = child_of(*link, *j);
      if (child == nullptr) continue;
      if (!is_moving(j->type) && !has_moving_joint(*child)) {
        // A fixed leaf (tool, sensor frame): part of this body.
        if (body != nullptr)
          merge_subtree(*child, to_body * to_transform(j->parent_to_joint_origin_transform), body->link);
        continue;
      }
      if (next != nullptr) {
        error = std::string(source) + ": link '" + link->name + "' branches into joints '" + next->name +
                "' and '" + j->name + "': only a serial chain (no branches) is supported";
        return false;
      }
      next = j.get();
    }
    if (next == nullptr) break;
    const Transform origin = to_body * to_transform(next->parent_to_joint_origin_transform);
    const ::urdf::Link* child = child_of(*link, *next);
    if (next->type == ::urdf::Joint::FIXED) {
      to_body = origin;
      link = child;
      continue;
    }
    if (next->type != ::urdf::Joint::REVOLUTE && next->type != ::urdf::Joint::CONTINUOUS) {
      error = std::string(source) + ": joint '" + next->name + "' is " + type_name(next->type) +
              ": only revolute and continuous joints are supported";
      return false;
    }
    const Vector3d axis(next->axis.x, next->axis.y, next->axis.z);
    if (!axis.allFinite() || !(axis.norm() > 0)) {
      error = std::string(source) + ": joint '" + next->name + "' has a zero axis";
      return false;
    }
    if (robot.size() == kMaxJoints) {
      error = std::string(source) + ": the chain has more than " + std::to_string(kMaxJoints) +
              " joints (joint '" + next->name + "'); at most " + std::to_string(kMaxJoints) +
              " are supported";
      return false;
    }
    ChainJoint cj;
    cj.name = next->name;
    cj.frame.origin_R = origin.R;
    cj.frame.origin_p = origin.p;
    cj.frame.axis = axis.normalized();
    robot.joints.push_back(cj);
    body = &robot.joints.back();
    to_body = Transform{};
    link = child;
  }
  if (robot.joints.empty()) {
    error =
        std::string(source) + ": no revolute or continuous joint below the root link '" + robot.root + "'";
    return false;
  }
  return true;
}

}  // namespace

int Robot::find(std::string_view name) const noexcept {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

bool read_urdf(const std::string& xml, std::string_view source, Robot& robot, std::string& error) {
  ::urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    CaptureLog log;
    try {
      model = ::urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      model.reset();
      reason = e.what();
    }
    if (reason.empty()) reason = log.first_error();
  }
  if (!model) {
    error = std::string(source) + ": not a valid URDF";
    if (!reason.empty()) error += " (" + reason + ")";
    return false;
  }
  Robot r;
  r.name = model->getName();
  if (!walk(*model, source, r, error)) return false;
  robot = std::move(r);
  return true;
}

bool read_urdf_file(const std::string& path, Robot& robot, std::string& error) {
  // A robot description is kilobytes; the cap keeps /dev/zero and the like finite.
  constexpr std::streamsize kMaxBytes = 16 << 20;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "--robot: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::string text(static_cast<std::size_t>(kMaxBytes) + 1, '\0');
  in.read(text.data(), kMaxBytes + 1);
  if (in.bad()) {
    error = "--robot: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  if (in.gcount() > kMaxBytes) {
    error = "--robot: '" + path + "' is larger than 16 MiB";
    return false;
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return read_urdf(text, path, robot, error);
}

bool parse_gravity(std::string_view text, Eigen::Vector3d& g, std::string& error) {
  Eigen::Vector3d v;
  std::string_view rest = text;
  for (int i = 0; i < 3; ++i) {
    const auto comma = rest.find(',');
    if ((i < 2) != (comma != std::string_view::npos)) {
      error = "--gravity: '" + std::string(text) + "' is not X,Y,Z (three numbers)";
      return false;
    }
    std::string_view item = rest.substr(0, comma);
    if (!item.empty() && item.front() == '+') item.remove_prefix(1);
    double x = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(x)) {
      error = "--gravity: '" + std::string(rest.substr(0, comma)) + "' in '" + std::string(text) +
              "' is not a finite number";
      return false;
    }
    v[i] = x;
    if (comma != std::string_view::npos) rest.remove_prefix(comma + 1);
  }
  g = v;
  return true;
}

}  // namespace flatarm::urdf
