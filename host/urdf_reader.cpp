// URDF -> validated plain description (see urdf_reader.h).
#include "stride/host/urdf_reader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/joint_map.h"

namespace stride::host {
namespace {

Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string dirname_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

bool ends_with(const std::string& file, const char* suffix) {
  std::string lower = file;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::size_t n = std::strlen(suffix);
  return lower.size() > n && lower.compare(lower.size() - n, n, suffix) == 0;
}

// Bounds of an STL (binary or ASCII) or OBJ mesh; false when unreadable or another format.
bool mesh_bounds(const std::string& file, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  std::string data;
  try {
    data = read_file(file);
  } catch (const Error&) {
    return false;
  }
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  std::size_t points = 0;
  auto add = [&](double x, double y, double z) {
    lo = lo.cwiseMin(Eigen::Vector3d(x, y, z));
    hi = hi.cwiseMax(Eigen::Vector3d(x, y, z));
    ++points;
  };
  const bool obj = ends_with(file, ".obj");
  const bool stl = ends_with(file, ".stl");
  if (stl && data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (84 + static_cast<std::uint64_t>(n) * 50 == data.size()) {  // binary STL
      for (std::uint32_t i = 0; i < n; ++i) {
        for (int v = 0; v < 3; ++v) {
          float xyz[3];
          std::memcpy(xyz, data.data() + 84 + i * 50 + 12 + v * 12, 12);
          add(xyz[0], xyz[1], xyz[2]);
        }
      }
      return points > 0 && lo.allFinite() && hi.allFinite();
    }
  }
  if (stl || obj) {  // ASCII STL ("vertex x y z") or OBJ ("v x y z")
    std::istringstream text(data);
    std::string word;
    while (text >> word) {
      if ((stl && word == "vertex") || (obj && word == "v")) {
        double x = 0, y = 0, z = 0;
        if (text >> x >> y >> z) add(x, y, z);
      }
    }
    return points > 0 && lo.allFinite() && hi.allFinite();
  }
  return false;
}

std::string resolve_mesh(const std::string& filename, const std::string& base_dir) {
  const std::string& f = filename;
  if (f.rfind("file://", 0) == 0) return f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    // package://PKG/rest: try rest beside the URDF and one level up.
    const std::string rest = f.substr(10);
    const auto slash = rest.find('/');
    const std::string tail = slash == std::string::npos ? rest : rest.substr(slash + 1);
    for (const std::string& dir : {base_dir, base_dir + "/..", base_dir + "/../.."}) {
      std::error_code error;
      if (std::filesystem::is_regular_file(dir + "/" + tail, error)) return dir + "/" + tail;
    }
    return tail;
  }
  if (!f.empty() && f[0] == '/') return f;
  return base_dir + "/" + f;
}

Eigen::Matrix3d inertia_of(const urdf::Inertial& in) {
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return inertia;
}

// A box of the link's mass and principal moments, along its principal axes.
UrdfShape inertia_matched_box(const urdf::Inertial& in) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia_of(in));
  const Eigen::Vector3d p = solver.eigenvalues();
  const double m = in.mass;
  const Eigen::Vector3d dims(6.0 * (p(1) + p(2) - p(0)) / m, 6.0 * (p(0) + p(2) - p(1)) / m,
                             6.0 * (p(0) + p(1) - p(2)) / m);
  UrdfShape box;
  box.size = dims.cwiseMax(1e-6).cwiseSqrt().cwiseMax(1e-3);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  Eigen::Isometry3d principal = Eigen::Isometry3d::Identity();
  principal.linear() = axes;
  box.pose = to_iso(in.origin) * principal;
  box.sized_by_inertia = true;
  return box;
}

// A mesh as its bounding box, else (unreadable) as the box matching the link's inertia.
UrdfShape mesh_as_box(const urdf::Link& link, const urdf::Mesh& mesh, const Eigen::Isometry3d& at,
                      const std::string& base_dir, UrdfRobot& robot) {
  UrdfShape box;
  Eigen::Vector3d lo, hi;
  if (mesh_bounds(resolve_mesh(mesh.filename, base_dir), lo, hi)) {
    const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    lo = lo.cwiseProduct(scale);
    hi = hi.cwiseProduct(scale);
    box.size = (hi - lo).cwiseAbs().cwiseMax(1e-3);
    box.pose = at * Eigen::Translation3d(0.5 * (lo + hi));
    robot.warnings.push_back(link.name + ": mesh " + mesh.filename +
                             " replaced by its bounding box");
  } else if (link.inertial && link.inertial->mass > 0.0) {
    box = inertia_matched_box(*link.inertial);
    robot.warnings.push_back(link.name + ": mesh " + mesh.filename +
                             " not readable; replaced by an inertia-matched box");
  } else {
    throw Error(robot.source + ": link '" + link.name + "': mesh " + mesh.filename +
                " is unreadable and the link has no inertia to size a box from");
  }
  box.from_mesh = true;
  return box;
}

// A collision shape's sizes must be positive, finite and of a kid-size robot: ODE aborts on a
// negative or NaN size, and a zero one collides with nothing.
constexpr double kMaxShapeSizeM = 10.0;

void check_shape_size(const urdf::Link& link, const UrdfShape& shape, const UrdfRobot& robot) {
  const char* const names[3][3] = {{"box size x", "box size y", "box size z"},
                                   {"cylinder radius", "cylinder length", nullptr},
                                   {"sphere radius", nullptr, nullptr}};
  const auto kind = static_cast<std::size_t>(shape.kind);
  for (int i = 0; i < 3; ++i) {
    const char* name = names[kind][i];
    const double size = shape.size[i];
    if (name == nullptr || (size > 0.0 && size <= kMaxShapeSizeM)) continue;
    std::ostringstream why;
    why << robot.source << ": link '" << link.name << "': collision " << name << " " << size
        << " m must be positive and at most " << kMaxShapeSizeM << " m";
    throw Error(why.str());
  }
}

UrdfShape read_shape(const urdf::Link& link, const urdf::Collision& c, const std::string& base_dir,
                     UrdfRobot& robot) {
  UrdfShape shape;
  shape.pose = to_iso(c.origin);
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = dynamic_cast<const urdf::Box&>(*c.geometry);
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(*c.geometry);
      shape.kind = UrdfShape::Kind::kCylinder;
      shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = dynamic_cast<const urdf::Sphere&>(*c.geometry);
      shape.kind = UrdfShape::Kind::kSphere;
      shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
      break;
    }
    case urdf::Geometry::MESH:
      shape = mesh_as_box(link, dynamic_cast<const urdf::Mesh&>(*c.geometry), shape.pose, base_dir,
                          robot);
      break;
  }
  check_shape_size(link, shape, robot);
  return shape;
}

UrdfLink read_link(const urdf::Link& link, const std::string& base_dir, UrdfRobot& robot) {
  UrdfLink out;
  out.name = link.name;
  // All collision shapes (URDF allows several per link).
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  for (const auto& c : collisions) {
    if (!c) continue;
    // urdfdom keeps a collision whose geometry it could not read, without its geometry.
    if (!c->geometry) {
      throw Error(robot.source + ": link '" + link.name +
                  "': a collision shape whose size urdfdom cannot read (not a number?)");
    }
    out.collisions.push_back(read_shape(link, *c, base_dir, robot));
  }
  if (link.inertial) {
    out.has_inertial = true;
    out.inertial.mass_kg = link.inertial->mass;
    out.inertial.pose = to_iso(link.inertial->origin);
    out.inertial.inertia = inertia_of(*link.inertial);
  }
  return out;
}

// Marks the frames (they need the robot's mass), then checks every other link's inertia.
void classify_and_check_links(UrdfRobot& robot) {
  double robot_mass = 0.0;
  for (const UrdfLink& link : robot.links) {
    if (link.has_inertial && link.inertial.mass_kg > 0.0) robot_mass += link.inertial.mass_kg;
  }
  const double limit = frame_mass_limit_kg(robot_mass);
  for (UrdfLink& link : robot.links) {
    const double mass = link.inertial.mass_kg;
    const Eigen::Matrix3d& inertia = link.inertial.inertia;
    link.frame = !link.has_inertial || (mass >= 0.0 && mass < limit && inertia.allFinite() &&
                                        inertia.cwiseAbs().maxCoeff() < limit * 1e-4);  // (1 cm)^2
    if (link.frame) continue;
    const std::string why =
        check_inertia(mass, inertia, extent_of(link.collisions, link.inertial.pose.translation()));
    if (!why.empty()) throw Error(robot.source + ": link '" + link.name + "': " + why);
  }
}

UrdfJoint::Type type_of(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: return UrdfJoint::Type::kRevolute;
    case urdf::Joint::CONTINUOUS: return UrdfJoint::Type::kContinuous;
    case urdf::Joint::FIXED: return UrdfJoint::Type::kFixed;
    default: return UrdfJoint::Type::kOther;
  }
}

UrdfJoint read_joint(const urdf::Joint& joint, int parent_link) {
  UrdfJoint out;
  out.name = joint.name;
  out.type = type_of(joint);
  out.parent_link = parent_link;
  out.origin = to_iso(joint.parent_to_joint_origin_transform);
  out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  if (joint.limits) {
    out.has_limits = true;
    out.lower_rad = joint.limits->lower;
    out.upper_rad = joint.limits->upper;
    out.effort_nm = joint.limits->effort;
    out.velocity_rad_s = joint.limits->velocity;
  }
  return out;
}

// Appends `link` and, depth first in urdfdom's order, its subtree.
void read_subtree(const urdf::ModelInterface& model, const urdf::Link& link,
                  const std::string& base_dir, UrdfRobot& robot) {
  const int index = static_cast<int>(robot.links.size());
  robot.links.push_back(read_link(link, base_dir, robot));
  for (const auto& joint : link.child_joints) {
    const urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
    if (!child) continue;
    const int joint_index = static_cast<int>(robot.joints.size());
    robot.joints.push_back(read_joint(*joint, index));
    robot.links[static_cast<std::size_t>(index)].child_joints.push_back(joint_index);
    robot.joints[static_cast<std::size_t>(joint_index)].child_link =
        static_cast<int>(robot.links.size());
    read_subtree(model, *child, base_dir, robot);
  }
}

}  // namespace

std::string check_inertia(double mass, const Eigen::Matrix3d& inertia, double extent) {
  std::ostringstream why;
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    why << "mass " << mass << " kg is not positive";
    return why.str();
  }
  if (!inertia.allFinite()) return "inertia is not finite";
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() >
      1e-9 * inertia.cwiseAbs().maxCoeff()) {
    return "inertia is not symmetric";
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Vector3d m = solver.eigenvalues();  // ascending
  if (!(m.minCoeff() > 0.0)) {
    why << "inertia is not positive definite (principal moments " << m.transpose() << ")";
    return why.str();
  }
  if (m(0) + m(1) < m(2) * (1.0 - 1e-6)) {
    why << "inertia breaks the triangle inequality (principal moments " << m.transpose() << ": "
        << m(0) << " + " << m(1) << " < " << m(2) << ")";
    return why.str();
  }
  const double gyration = std::sqrt(m(2) / mass);  // largest radius of gyration
  if (extent > 0.0) {
    // Mass within `extent` of the centre cannot have a moment above m extent^2 (slack 2x);
    // one below m (extent/50)^2 is wrong by orders of magnitude.
    if (gyration > std::sqrt(2.0) * extent) {
      why << "inertia is implausibly large for its mass and size (radius of gyration " << gyration
          << " m, link extent " << extent << " m)";
      return why.str();
    }
    if (gyration < extent / 50.0) {
      why << "inertia is implausibly small for its mass and size (radius of gyration " << gyration
          << " m, link extent " << extent << " m)";
      return why.str();
    }
  } else if (gyration > 1.0 || gyration < 1e-4) {
    why << "inertia is implausible for a kid-size robot's link (radius of gyration " << gyration
        << " m)";
    return why.str();
  }
  return {};
}

double frame_mass_limit_kg(double robot_mass_kg) { return std::max(1e-6, 1e-4 * robot_mass_kg); }

double extent_of(const std::vector<UrdfShape>& shapes, const Eigen::Vector3d& centre) {
  double r = 0.0;
  for (const auto& s : shapes) {
    if (s.sized_by_inertia) continue;
    double half_diag = 0.0;
    switch (s.kind) {
      case UrdfShape::Kind::kBox: half_diag = 0.5 * s.size.norm(); break;
      case UrdfShape::Kind::kCylinder: half_diag = std::hypot(s.size.x(), 0.5 * s.size.y()); break;
      case UrdfShape::Kind::kSphere: half_diag = s.size.x(); break;
    }
    r = std::max(r, (s.pose.translation() - centre).norm() + half_diag);
  }
  return r;
}

int UrdfRobot::find_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfRobot::find_link(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// Collects urdfdom's error messages, each on one line.
struct UrdfErrors : console_bridge::OutputHandler {
  std::string text;  // "message; message; ..."
  void log(const std::string& message, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    text += (text.empty() ? "" : "; ") + message.substr(0, message.find('\n'));
  }
};

}  // namespace

UrdfRobot parse_urdf(const std::string& xml, const std::string& source,
                     const std::string& base_dir) {
  // urdfdom logs its own multi-line complaints; we report one line instead. It also drops a
  // link's visual and collision elements it cannot read (a size of nan) with no more than such a
  // complaint, so any error refuses the file.
  UrdfErrors errors;
  console_bridge::useOutputHandler(&errors);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  if (!model || !model->getRoot()) {
    throw Error(source + ": not a valid URDF (urdfdom could not parse it)");
  }
  if (!errors.text.empty()) throw Error(source + ": " + errors.text);
  UrdfRobot robot;
  robot.name = model->getName();
  robot.source = source;
  read_subtree(*model, *model->getRoot(), base_dir, robot);
  classify_and_check_links(robot);
  return robot;
}

UrdfRobot read_urdf(const std::string& path) {
  const std::string text = read_file(path);
  if (text.find("<robot") == std::string::npos) {
    throw Error(path + ": not a URDF (no <robot> element)");
  }
  UrdfRobot robot = parse_urdf(text, path, dirname_of(path));
  const std::string robot_file = robot_file_path(path);
  if (std::filesystem::exists(robot_file)) apply_joint_map(load_joint_map(robot_file), robot);
  return robot;
}

}  // namespace stride::host
