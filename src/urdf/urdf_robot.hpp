#pragma once
/// @file urdf_robot.hpp
/// A serial elastic-joint robot from a URDF file and a joints TOML file: what the command line
/// reads before it plans (or simulates) a chain. Not real-time (strings, vectors, urdfdom).
///
/// URDF (read with urdfdom): the chain runs from the root link to the tip through revolute and
/// continuous joints. Fixed joints are merged: their transforms are composed into the next
/// joint's origin, and the links they attach (their masses and inertias) join the body they
/// are fixed to; a fixed subtree with no moving joint (a tool, a sensor frame) is merged
/// whole. Links fixed to the root do not move and are dropped. A prismatic, planar, floating
/// or unknown joint, and a link with two moving subtrees, are errors naming the joint. q = 0 is
/// the URDF's zero configuration.
///
/// Joints TOML: one table per URDF joint, every key required:
///   [joints.NAME]
///   Ks = ...  Jh = ...  b = ...  fc = ...  Km = ...  Kg = ...  Rm = ...
///   eta_g = ...  eta_m = ...  vmax = ...  imax = ...
/// Unknown joint names, unknown keys and missing keys are errors naming them.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "flatarm/chain/description.hpp"

namespace flatarm::urdf {

/// The real-time core's chains are compiled for N = 1..kMaxJoints.
inline constexpr int kMaxJoints = 7;

/// One moving joint and the rigid body it turns.
struct ChainJoint {
  std::string name;                   ///< the URDF joint name (CSV columns, TOML tables)
  chain::JointFrame<double> frame{};  ///< fixed joints before it composed in
  chain::LinkInertia<double> link{};  ///< its child link with every link fixed to it
  chain::JointDrive<double> drive{};  ///< from the joints TOML
  chain::JointAmplifier<double> amplifier{};
};

struct Robot {
  std::string name;                          ///< <robot name="...">
  std::string root;                          ///< the root link
  std::vector<ChainJoint> joints;            ///< root to tip
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in the root link's frame [m/s^2]
  int size() const noexcept { return static_cast<int>(joints.size()); }
  /// The joint called `name`, or -1.
  int find(std::string_view name) const noexcept;
};

/// Reads the chain from URDF text (`source` names it in messages). Drives are left at their
/// defaults; load the joints TOML next. Returns false with a message.
bool read_urdf(const std::string& xml, std::string_view source, Robot& robot, std::string& error);
bool read_urdf_file(const std::string& path, Robot& robot, std::string& error);

/// Sets every joint's drive and amplifier from joints TOML text (see the file comment).
bool load_joints_toml(std::string_view text, std::string_view source, Robot& robot, std::string& error);
bool load_joints_file(const std::string& path, Robot& robot, std::string& error);

/// Applies one "JOINT.KEY=VALUE" (the key after the last '.' before '=').
bool apply_joint_set(std::string_view assignment, Robot& robot, std::string& error);

/// "X,Y,Z" (finite numbers) into g.
bool parse_gravity(std::string_view text, Eigen::Vector3d& g, std::string& error);

/// Empty when every joint's constants pass the single link's rules (Ks > 0, b >= 0, eta in
/// (0, 1], ...) and the geometry is finite; else e.g. "joint 'elbow': Ks must be > 0 (got -1)".
/// With `as_float`, the values are checked after rounding to float.
std::string check_robot(const Robot& robot, bool as_float = false);

/// The robot as the core's description (robot.size() must be N).
template <int N>
chain::ChainDescription<double, N> description(const Robot& robot) {
  chain::ChainDescription<double, N> d{};
  for (int j = 0; j < N; ++j) {
    const ChainJoint& cj = robot.joints[static_cast<std::size_t>(j)];
    d.joints[j] = cj.frame;
    d.links[j] = cj.link;
    d.drives[j] = cj.drive;
    d.amplifiers[j] = cj.amplifier;
  }
  d.gravity = robot.gravity;
  return d;
}

/// Calls f(std::integral_constant<int, N>{}) for N = n in 1..kMaxJoints: the run-time joint
/// count to the core's compile-time N. Every instantiation must return the same type.
template <class F>
decltype(auto) with_joint_count(int n, F&& f) {
  switch (n) {
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 7: return f(std::integral_constant<int, 7>{});
    default: return f(std::integral_constant<int, 1>{});  // read_urdf guarantees 1 <= n <= 7
  }
}

}  // namespace flatarm::urdf
