#pragma once
// Helpers of the chain tests: the example robots, KDL's chain built straight from urdfdom's
// model (as kdl_parser does, fixed joints as KDL segments of their own: independent of
// flatarm_urdf's merging), and KDL's Newton-Euler.

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatarm_test.hpp"
#include "urdf_robot.hpp"

namespace flatarm::test {

inline std::string robot_path(const std::string& name) {
  return std::string(FLATARM_ROBOTS_DIR) + "/" + name;
}

/// An example robot with its joints TOML (throws on failure: tests only).
inline urdf::Robot load_robot(const std::string& stem) {
  urdf::Robot r;
  std::string error;
  if (!urdf::read_urdf_file(robot_path(stem + ".urdf"), r, error)) throw std::runtime_error(error);
  if (!urdf::load_joints_file(robot_path(stem + ".toml"), r, error)) throw std::runtime_error(error);
  return r;
}

inline KDL::Frame kdl_frame(const ::urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

/// KDL's chain from the URDF text, root to tip along the only child of each link.
inline KDL::Chain kdl_chain_from_urdf(const std::string& path) {
  const ::urdf::ModelInterfaceSharedPtr model = ::urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error("urdfdom cannot read " + path);
  KDL::Chain chain;
  ::urdf::LinkConstSharedPtr link = model->getRoot();
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() != 1) throw std::runtime_error("not a serial chain");
    const ::urdf::JointSharedPtr& j = link->child_joints[0];
    const ::urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    const KDL::Frame origin = kdl_frame(j->parent_to_joint_origin_transform);
    KDL::Joint joint(j->name, KDL::Joint::None);
    if (j->type == ::urdf::Joint::REVOLUTE || j->type == ::urdf::Joint::CONTINUOUS)
      joint = KDL::Joint(j->name, origin.p, origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z),
                         KDL::Joint::RotAxis);
    KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();
    if (child->inertial) {
      const ::urdf::Inertial& in = *child->inertial;
      const KDL::Frame io = kdl_frame(in.origin);
      const KDL::RotationalInertia Ic(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
      const KDL::RigidBodyInertia rotated = io.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), Ic);
      inertia = KDL::RigidBodyInertia(in.mass, io.p, rotated.getRotationalInertia());
    }
    chain.addSegment(KDL::Segment(child->name, joint, origin, inertia));
    link = child;
  }
  return chain;
}

/// KDL's rigid inverse dynamics.
template <int N>
std::array<double, N> kdl_torque(const KDL::Chain& chain, const Eigen::Vector3d& gravity,
                                 const std::array<double, N>& q, const std::array<double, N>& qd,
                                 const std::array<double, N>& qdd) {
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  KDL::JntArray jq(N), jqd(N), jqdd(N), tau(N);
  for (int j = 0; j < N; ++j) {
    jq(j) = q[j];
    jqd(j) = qd[j];
    jqdd(j) = qdd[j];
  }
  KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  if (solver.CartToJnt(jq, jqd, jqdd, wrenches, tau) != 0) throw std::runtime_error("KDL RNE failed");
  std::array<double, N> out{};
  for (int j = 0; j < N; ++j) out[j] = tau(j);
  return out;
}

}  // namespace flatarm::test
