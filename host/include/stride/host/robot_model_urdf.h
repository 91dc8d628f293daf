// Reads a URDF (host::read_urdf) into the gait's robot model (stride/gait/robot_model.h): leg
// geometry from the leg joints' zero-pose frames and the foot's collision box, joint and servo
// limits from each joint's <limit>, total mass and the zero-pose centre of mass from the links'
// inertials. A joint of stride/joints.h the robot lacks (arms, waist, neck) is left out of the
// model's `joints`; the leg joints are required.
#pragma once

#include <string>

#include "stride/gait/robot_model.h"

namespace stride::host {

/// Loads `path`. Throws Error ("PATH: joint 'r_knee': ...") when the file is unreadable or
/// not a URDF, a leg joint of stride/joints.h is missing, a joint is not revolute, has no limits or
/// an axis other than docs/method.md §10's, the legs are not mirror images, or the foot has no box;
/// and for read_urdf's reasons (a non-physical inertia, naming the link).
gait::RobotModel load_robot_model_urdf(const std::string& path);

/// As load_robot_model_urdf, from URDF text; `source` names it in errors.
gait::RobotModel parse_robot_model_urdf(const std::string& xml, const std::string& source);

}  // namespace stride::host
