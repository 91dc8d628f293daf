// A robot file (ROBOT.robot.yaml next to ROBOT.urdf, docs/formats.md "Robot files"): which URDF
// joint plays each of the gait's joints (stride/joints.h), with its sign and offset. A robot
// without one is read by the HIT-2's names. host::read_urdf applies the map, so the gait's model
// reader, the simulator and the tools see the gait's joint names and angles.
#pragma once

#include <array>
#include <string>

#include "stride/gait/motion.h"
#include "stride/gait/robot_model.h"
#include "stride/host/urdf_reader.h"
#include "stride/joints.h"

namespace stride::host {

/// The URDF joint behind one of the gait's joints: urdf_angle = sign * gait_angle + offset_rad.
struct JointBinding {
  std::string urdf_joint;
  double sign = 1.0;  // 1 or -1
  double offset_rad = 0.0;
};

/// A robot's joint map: a binding per joint it has (JointSet `joints`), none for the others.
struct JointMap {
  std::string source;  // the robot file
  JointSet joints = 0;
  std::array<JointBinding, kNumJoints> bindings = {};
};

/// The robot file of a URDF: DIR/STEM.robot.yaml for DIR/STEM.urdf.
std::string robot_file_path(const std::string& urdf_path);

/// Reads a robot file. Throws Error with one line naming the file and the key: unreadable or
/// malformed YAML, an unknown key or joint, a leg joint missing, a URDF joint named twice or
/// empty, a sign other than 1 or -1, an offset not finite or beyond +-pi.
JointMap load_joint_map(const std::string& path);
/// As load_joint_map, from YAML text (`where` names it in errors).
JointMap parse_joint_map(const std::string& text, const std::string& where);

/// Renames the mapped joints of `urdf` to the gait's names, turns each axis by its sign and its
/// zero by its offset (the offset folds into the joint's origin, the limits follow), so the
/// URDF's kinematics read in the gait's angles. Throws Error ("ROBOT-FILE: joints.KEY.urdf:
/// ...") when a mapped joint is not in the URDF or does not turn, or when an unmapped URDF joint
/// carries one of the gait's names.
void apply_joint_map(const JointMap& map, UrdfRobot& urdf);

/// Checks that `library` is for the robot of `robot_path` (`model`, its `robot_name`): the same
/// robot name and the same joints. Throws Error with one line naming both files otherwise.
void check_library_robot(const gait::MotionLibrary& library, const std::string& library_path,
                         const gait::RobotModel& model, const std::string& robot_name,
                         const std::string& robot_path);

}  // namespace stride::host
