#include "stride/host/camera_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "stride/host/error.h"
#include "stride/host/file_io.h"
#include "stride/host/yaml_text.h"
#include "stride/math/se2.h"

namespace stride::host {
namespace {

constexpr double kDegToRad = math::kPiDouble / 180.0;

// The field of view that a focal length may give: a pinhole camera's, short of a fisheye's
// 180 deg and wider than a telescope's 1 deg.
constexpr double kMinFieldOfViewDeg = 1.0;
constexpr double kMaxFieldOfViewDeg = 170.0;

// Mount offsets and angles beyond these are typing errors, not robots.
constexpr double kMaxMountOffsetM = 10.0;
constexpr double kMaxMountAngleDeg = 360.0;

double number(const YAML::Node& map, const char* key, const std::string& where, bool required,
              double fallback, double limit = HUGE_VAL) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) throw Error(where + ": missing '" + key + "'");
    return fallback;
  }
  return yaml_number(n, where, key, -limit, limit);
}

// A focal length of `size_px` pixels across must give a plausible field of view.
void check_focal(double focal_px, double size_px, const char* key, const std::string& where) {
  const double fov_deg = 2.0 * std::atan(0.5 * size_px / focal_px) / kDegToRad;
  if (!(focal_px > 0.0) || fov_deg < kMinFieldOfViewDeg || fov_deg > kMaxFieldOfViewDeg) {
    std::ostringstream why;
    why << where << ": " << key << ": " << focal_px << " px gives a field of view of " << fov_deg
        << " deg over " << size_px << " px, outside " << kMinFieldOfViewDeg << ".."
        << kMaxFieldOfViewDeg << " deg";
    throw Error(why.str());
  }
}

}  // namespace

vision::CameraPose CameraConfig::pose() const {
  return vision::make_camera_pose(mount.x_m, mount.y_m, mount.height_m,
                                  static_cast<float>(mount.yaw_deg * kDegToRad),
                                  static_cast<float>(mount.pitch_down_deg * kDegToRad),
                                  static_cast<float>(mount.roll_deg * kDegToRad));
}

vision::CameraIntrinsics CameraConfig::scaled_to(int width_px, int height_px) const {
  vision::CameraIntrinsics k = intrinsics;
  const float sx = static_cast<float>(width_px) / static_cast<float>(intrinsics.width_px);
  const float sy = static_cast<float>(height_px) / static_cast<float>(intrinsics.height_px);
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px *= sx;
  k.fy_px *= sy;
  // Pixel centres: (c + 0.5) scales, c does not.
  k.cx_px = (intrinsics.cx_px + 0.5f) * sx - 0.5f;
  k.cy_px = (intrinsics.cy_px + 0.5f) * sy - 0.5f;
  return k;
}

CameraConfig parse_camera_config(const std::string& text, const std::string& where) {
  return yaml_guarded(where, [&] {
    const YAML::Node root = parse_yaml_text(text, where);
    if (!root.IsMap()) throw Error(where + ": expected a YAML map of camera parameters");
    CameraConfig c;
    c.name = root["name"] ? yaml_string(root["name"], where, "name") : std::string("camera");
    const double w = number(root, "width_px", where, true, 0);
    const double h = number(root, "height_px", where, true, 0);
    if (w < 2 || h < 2 || w > 8192 || h > 8192 || std::floor(w) != w || std::floor(h) != h) {
      throw Error(where + ": width_px/height_px must be integers in 2..8192");
    }
    c.intrinsics.width_px = static_cast<int>(w);
    c.intrinsics.height_px = static_cast<int>(h);
    const double fx = number(root, "fx_px", where, true, 0);
    const double fy = number(root, "fy_px", where, true, 0);
    if (fx <= 0 || fy <= 0) throw Error(where + ": fx_px and fy_px must be positive");
    check_focal(fx, w, "fx_px", where);
    check_focal(fy, h, "fy_px", where);
    c.intrinsics.fx_px = static_cast<float>(fx);
    c.intrinsics.fy_px = static_cast<float>(fy);
    c.intrinsics.cx_px =
        static_cast<float>(number(root, "cx_px", where, false, (w - 1) / 2, 2 * w));
    c.intrinsics.cy_px =
        static_cast<float>(number(root, "cy_px", where, false, (h - 1) / 2, 2 * h));
    const YAML::Node m = root["mount"];
    if (m) {
      if (!m.IsMap()) throw Error(where + ": mount: expected a map");
      const std::string mw = where + ": mount";
      c.mount.x_m = static_cast<float>(number(m, "x_m", mw, false, 0.0, kMaxMountOffsetM));
      c.mount.y_m = static_cast<float>(number(m, "y_m", mw, false, 0.0, kMaxMountOffsetM));
      c.mount.height_m = static_cast<float>(number(m, "height_m", mw, true, 0.0, kMaxMountOffsetM));
      c.mount.yaw_deg = static_cast<float>(number(m, "yaw_deg", mw, false, 0.0, kMaxMountAngleDeg));
      c.mount.pitch_down_deg =
          static_cast<float>(number(m, "pitch_down_deg", mw, true, 0.0, kMaxMountAngleDeg));
      c.mount.roll_deg =
          static_cast<float>(number(m, "roll_deg", mw, false, 0.0, kMaxMountAngleDeg));
      if (c.mount.height_m <= 0.0f) throw Error(where + ": mount.height_m must be positive");
      if (c.mount.pitch_down_deg <= 0.0f || c.mount.pitch_down_deg >= 90.0f) {
        throw Error(where + ": mount.pitch_down_deg must lie in (0, 90) to see the floor");
      }
    }
    return c;
  });
}

CameraConfig load_camera_config(const std::string& path) {
  return parse_camera_config(read_file(path), path);
}

}  // namespace stride::host
