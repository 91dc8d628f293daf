// The one URDF reader (urdfdom) of the gait's robot model and the simulator: a plain description
// of the links (inertials, collision shapes) and joints (type, origin, axis, limits), validated
// once. Meshes become boxes here (their bounding box, else a box matching the link's inertia),
// so every consumer sees only boxes, cylinders and spheres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace stride::host {

/// A link's mass and inertia.
struct UrdfInertial {
  double mass_kg = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre of mass frame, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the centre, in that frame
};

/// A collision primitive of a link.
struct UrdfShape {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length, -;
                                                   // sphere: radius, -, -
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the link frame
  bool from_mesh = false;                                  // a mesh replaced by a box
  bool sized_by_inertia = false;  // an unreadable mesh's stand-in: says nothing of the size
};

struct UrdfLink {
  std::string name;
  /// A frame (camera, IMU, sole, ...): no <inertial>, or a mass under frame_mass_limit_kg with
  /// every inertia entry under that mass times (1 cm)^2. A frame is never checked on its own;
  /// fixed to a link with mass it is part of that link's body.
  bool frame = false;
  bool has_inertial = false;
  UrdfInertial inertial;
  std::vector<UrdfShape> collisions;
  std::vector<int> child_joints;  // indices in UrdfRobot::joints, in urdfdom's order
};

struct UrdfJoint {
  enum class Type { kRevolute, kContinuous, kFixed, kOther };
  std::string name;
  Type type = Type::kOther;
  int parent_link = -1;  // indices in UrdfRobot::links
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent's
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // in the child frame, as written
  bool has_limits = false;
  double lower_rad = 0.0, upper_rad = 0.0, effort_nm = 0.0, velocity_rad_s = 0.0;
};

struct UrdfRobot {
  std::string name;
  std::string source;           // the file it came from, for messages
  std::vector<UrdfLink> links;  // links[0] is the root; parents come before their children
  std::vector<UrdfJoint> joints;
  std::vector<std::string> warnings;  // e.g. a mesh replaced by its bounding box

  /// Index by name, -1 when absent.
  int find_joint(const std::string& joint_name) const;
  int find_link(const std::string& link_name) const;
};

/// Reads and validates a URDF file. Throws Error with one line naming the file and the link at
/// fault: unreadable file, no <robot> element, malformed URDF, a mesh unreadable on a link
/// without inertia, a non-physical inertia of a link that is not a frame (see check_inertia).
/// A robot file beside it (stride/host/joint_map.h) renames its joints to the gait's and turns
/// them to the gait's signs and zeros; without one the joints keep the URDF's names.
UrdfRobot read_urdf(const std::string& path);

/// As read_urdf, from URDF text (`source` names it in errors; meshes resolve relative to
/// `base_dir`).
UrdfRobot parse_urdf(const std::string& xml, const std::string& source,
                     const std::string& base_dir = ".");

/// Checks one inertia; returns an empty string when physical, else what is wrong: a mass not
/// positive, not positive definite, breaking the triangle inequality, implausible for the mass
/// and `extent_m` (radius of the link's collision geometry around its centre of mass; 0: unknown).
std::string check_inertia(double mass_kg, const Eigen::Matrix3d& inertia, double extent_m);

/// The mass under which a link without inertia is a frame: 1e-4 of the robot's mass (all links
/// together), at least 1e-6 kg. A tenth of a gram on a 6 kg robot moves its centre by microns.
double frame_mass_limit_kg(double robot_mass_kg);

/// Radius around `centre` of the shapes (all in one frame) that carry a size: inertia-sized
/// stand-ins are left out. 0 when no shape does (the size is unknown).
double extent_of(const std::vector<UrdfShape>& shapes, const Eigen::Vector3d& centre);

}  // namespace stride::host
