// URDF -> validated body/hinge model (see urdf_loader.h).
#include "urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "stride/host/error.h"

namespace stride::sim {
namespace {

using host::Error;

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

// Bounds of an STL (binary or ASCII) or OBJ mesh; false when unreadable or another format.
bool mesh_bounds(const std::string& file, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  std::size_t points = 0;
  auto add = [&](double x, double y, double z) {
    lo = lo.cwiseMin(Eigen::Vector3d(x, y, z));
    hi = hi.cwiseMax(Eigen::Vector3d(x, y, z));
    ++points;
  };
  std::string lower = file;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool obj = lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".obj") == 0;
  const bool stl = lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".stl") == 0;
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
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) return f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    // package://PKG/rest: try rest beside the URDF and one level up.
    const std::string rest = f.substr(10);
    const auto slash = rest.find('/');
    const std::string tail = slash == std::string::npos ? rest : rest.substr(slash + 1);
    for (const std::string& dir : {base_dir, base_dir + "/..", base_dir + "/../.."}) {
      std::ifstream probe(dir + "/" + tail);
      if (probe) return dir + "/" + tail;
    }
    return tail;
  }
  if (!f.empty() && f[0] == '/') return f;
  return base_dir + "/" + f;
}

double extent_of(const std::vector<GeomSpec>& geoms, const Eigen::Vector3d& com) {
  double r = 0.0;
  for (const auto& g : geoms) {
    double half_diag = 0.0;
    switch (g.kind) {
      case GeomSpec::Kind::kBox: half_diag = 0.5 * g.size.norm(); break;
      case GeomSpec::Kind::kCylinder: half_diag = std::hypot(g.size.x(), 0.5 * g.size.y()); break;
      case GeomSpec::Kind::kSphere: half_diag = g.size.x(); break;
    }
    r = std::max(r, (g.pose.translation() - com).norm() + half_diag);
  }
  return r;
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

int RobotModel::find_joint(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_frame(const std::string& n) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].link == n) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_body(const std::string& n) const {
  const int f = find_frame(n);
  return f < 0 ? -1 : frames[static_cast<std::size_t>(f)].body;
}

double RobotModel::total_mass_kg() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.mass_kg;
  return m;
}

Eigen::Vector3d RobotModel::com() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& b : bodies) c += b.mass_kg * b.com;
  return c / total_mass_kg();
}

RobotModel parse_urdf(const std::string& xml, const std::string& source,
                      const std::string& base_dir) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf || !urdf->getRoot()) throw Error(source + ": not a valid URDF");
  RobotModel model;
  model.name = urdf->getName();
  model.source = source;

  // Per-body accumulators of mass moments, so merged links combine exactly.
  struct Acc {
    double m = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();   // sum m_i c_i
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // sum (R I R^T + m_i (c.c E - c c^T))
  };
  std::vector<Acc> acc;

  const std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& world, int body) {
        const auto b = static_cast<std::size_t>(body);
        model.bodies[b].links.push_back(link->name);
        model.frames.push_back({link->name, body, world});
        // Collision shapes (all of them; URDF allows several per link).
        std::vector<urdf::CollisionSharedPtr> collisions = link->collision_array;
        if (collisions.empty() && link->collision) collisions.push_back(link->collision);
        std::vector<GeomSpec> link_geoms;
        for (const auto& c : collisions) {
          if (!c || !c->geometry) continue;
          GeomSpec g;
          g.link = link->name;
          g.pose = world * to_iso(c->origin);
          switch (c->geometry->type) {
            case urdf::Geometry::BOX: {
              const auto* box = dynamic_cast<const urdf::Box*>(c->geometry.get());
              g.kind = GeomSpec::Kind::kBox;
              g.size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
              break;
            }
            case urdf::Geometry::CYLINDER: {
              const auto* cyl = dynamic_cast<const urdf::Cylinder*>(c->geometry.get());
              g.kind = GeomSpec::Kind::kCylinder;
              g.size = Eigen::Vector3d(cyl->radius, cyl->length, 0.0);
              break;
            }
            case urdf::Geometry::SPHERE: {
              const auto* sph = dynamic_cast<const urdf::Sphere*>(c->geometry.get());
              g.kind = GeomSpec::Kind::kSphere;
              g.size = Eigen::Vector3d(sph->radius, 0.0, 0.0);
              break;
            }
            case urdf::Geometry::MESH: {
              const auto* mesh = dynamic_cast<const urdf::Mesh*>(c->geometry.get());
              const Eigen::Vector3d scale(mesh->scale.x, mesh->scale.y, mesh->scale.z);
              Eigen::Vector3d lo, hi;
              const std::string file = resolve_mesh(mesh->filename, base_dir);
              g.kind = GeomSpec::Kind::kBox;
              g.from_mesh = true;
              if (mesh_bounds(file, lo, hi)) {
                lo = lo.cwiseProduct(scale);
                hi = hi.cwiseProduct(scale);
                g.size = (hi - lo).cwiseAbs().cwiseMax(1e-3);
                g.pose = g.pose * Eigen::Translation3d(0.5 * (lo + hi));
                model.warnings.push_back(link->name + ": mesh " + mesh->filename +
                                         " replaced by its bounding box");
              } else if (link->inertial && link->inertial->mass > 0.0) {
                // A box of the same mass and principal moments, along the principal axes.
                const auto& in = *link->inertial;
                Eigen::Matrix3d inertia;
                inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
                const Eigen::Vector3d p = solver.eigenvalues();
                const double m = in.mass;
                Eigen::Vector3d dims(6.0 * (p(1) + p(2) - p(0)) / m, 6.0 * (p(0) + p(2) - p(1)) / m,
                                     6.0 * (p(0) + p(1) - p(2)) / m);
                g.size = dims.cwiseMax(1e-6).cwiseSqrt().cwiseMax(1e-3);
                Eigen::Matrix3d axes = solver.eigenvectors();
                if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
                Eigen::Isometry3d principal = Eigen::Isometry3d::Identity();
                principal.linear() = axes;
                g.pose = world * to_iso(in.origin) * principal;
                model.warnings.push_back(link->name + ": mesh " + mesh->filename +
                                         " not readable; replaced by an inertia-matched box");
              } else {
                throw Error(source + ": link '" + link->name + "': mesh " + mesh->filename +
                                 " is unreadable and the link has no inertia "
                                 "to size a box from");
              }
              break;
            }
          }
          link_geoms.push_back(g);
        }
        // Mass and inertia, validated per link.
        if (link->inertial && link->inertial->mass != 0.0) {
          const auto& in = *link->inertial;
          const Eigen::Isometry3d frame = world * to_iso(in.origin);
          Eigen::Matrix3d local;
          local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
          const std::string why =
              check_inertia(in.mass, local, extent_of(link_geoms, frame.translation()));
          if (!why.empty()) throw Error(source + ": link '" + link->name + "': " + why);
          const Eigen::Matrix3d r = frame.linear();
          const Eigen::Vector3d c = frame.translation();
          acc[b].m += in.mass;
          acc[b].first += in.mass * c;
          acc[b].second +=
              r * local * r.transpose() +
              in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
        }
        for (auto& g : link_geoms) model.bodies[b].geoms.push_back(g);
        // Children.
        for (const auto& joint : link->child_joints) {
          const urdf::LinkConstSharedPtr child = urdf->getLink(joint->child_link_name);
          if (!child) continue;
          const Eigen::Isometry3d child_world =
              world * to_iso(joint->parent_to_joint_origin_transform);
          if (joint->type == urdf::Joint::FIXED) {
            visit(child, child_world, body);
            continue;
          }
          if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
            throw Error(source + ": joint '" + joint->name +
                             "': only revolute, continuous and fixed joints can be simulated");
          }
          JointSpec j;
          j.name = joint->name;
          j.parent = body;
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!(axis.norm() > 1e-9)) {
            throw Error(source + ": joint '" + joint->name + "': axis is zero");
          }
          j.axis = (child_world.linear() * axis).normalized();
          j.anchor = child_world.translation();
          j.limited = joint->type == urdf::Joint::REVOLUTE;
          if (joint->limits) {
            j.lower_rad = joint->limits->lower;
            j.upper_rad = joint->limits->upper;
            if (joint->limits->effort > 0.0) {
              j.effort_nm = std::min(joint->limits->effort, Hsr5990tg::kStallTorqueNm);
            }
            if (joint->limits->velocity > 0.0) {
              j.velocity_radps = std::min(joint->limits->velocity, Hsr5990tg::kSpeedRadPerS);
            }
          } else if (j.limited) {
            throw Error(source + ": joint '" + joint->name +
                             "': revolute joint without limits");
          }
          if (j.limited && !(j.lower_rad <= j.upper_rad)) {
            throw Error(source + ": joint '" + joint->name + "': lower limit above upper");
          }
          const int child_body = static_cast<int>(model.bodies.size());
          j.child = child_body;
          BodySpec spec;
          spec.name = child->name;
          spec.parent = body;
          spec.joint = static_cast<int>(model.joints.size());
          model.bodies.push_back(spec);
          acc.emplace_back();
          model.joints.push_back(j);
          visit(child, child_world, child_body);
        }
      };

  BodySpec root;
  root.name = urdf->getRoot()->name;
  model.bodies.push_back(root);
  acc.emplace_back();
  visit(urdf->getRoot(), Eigen::Isometry3d::Identity(), 0);

  if (model.joints.empty()) {
    throw Error(source + ": the robot has no movable (revolute or continuous) joints");
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    auto& body = model.bodies[i];
    const Acc& a = acc[i];
    if (!(a.m > 0.0)) {
      throw Error(source + ": link '" + body.name +
                       "' has no mass (nor any link fixed to it); a moving link needs one");
    }
    body.mass_kg = a.m;
    body.com = a.first / a.m;
    body.inertia = a.second - a.m * (body.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                     body.com * body.com.transpose());
    const std::string why = check_inertia(body.mass_kg, body.inertia, 0.0);
    if (!why.empty() && body.links.size() > 1) {
      throw Error(source + ": merged body '" + body.name + "': " + why);
    }
  }
  return model;
}

RobotModel load_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().find("<robot") == std::string::npos) {
    throw Error(path + ": not a URDF (no <robot> element)");
  }
  return parse_urdf(text.str(), path, dirname_of(path));
}

}  // namespace stride::sim
