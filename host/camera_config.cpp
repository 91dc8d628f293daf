#include "stride/host/camera_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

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

// The image size: integers in 2..8192.
void set_size(double w, double h, const std::string& keys, const std::string& where,
              vision::CameraIntrinsics& in) {
  if (w < 2 || h < 2 || w > 8192 || h > 8192 || std::floor(w) != w || std::floor(h) != h) {
    throw Error(where + ": " + keys + " must be integers in 2..8192");
  }
  in.width_px = static_cast<int>(w);
  in.height_px = static_cast<int>(h);
}

// Stride's pinhole keys (the camera's form 1).
void parse_pinhole(const YAML::Node& root, const std::string& where, CameraConfig& c) {
  const double w = number(root, "width_px", where, true, 0);
  const double h = number(root, "height_px", where, true, 0);
  set_size(w, h, "width_px/height_px", where, c.intrinsics);
  const double fx = number(root, "fx_px", where, true, 0);
  const double fy = number(root, "fy_px", where, true, 0);
  if (fx <= 0 || fy <= 0) throw Error(where + ": fx_px and fy_px must be positive");
  check_focal(fx, w, "fx_px", where);
  check_focal(fy, h, "fy_px", where);
  c.intrinsics.fx_px = static_cast<float>(fx);
  c.intrinsics.fy_px = static_cast<float>(fy);
  c.intrinsics.cx_px = static_cast<float>(number(root, "cx_px", where, false, (w - 1) / 2, 2 * w));
  c.intrinsics.cy_px = static_cast<float>(number(root, "cy_px", where, false, (h - 1) / 2, 2 * h));
}

// A camera_info matrix {rows, cols, data}: `rows` x `cols` finite numbers, row by row.
std::vector<double> info_matrix(const YAML::Node& root, const char* key, int rows, int cols,
                                const std::string& where, double limit = HUGE_VAL) {
  const YAML::Node m = root[key];
  if (!m) yaml_fail(where, key, "missing");
  if (!m.IsMap()) yaml_fail(where, key, "expected a map {rows, cols, data}, got " + yaml_shown(m));
  const std::string k(key);
  const long long r = yaml_integer(m["rows"], where, k + ".rows", 0, 64);
  const long long n = yaml_integer(m["cols"], where, k + ".cols", 0, 64);
  if (r != rows || n != cols) {
    yaml_fail(where, k,
              std::to_string(r) + "x" + std::to_string(n) + " where a " + std::to_string(rows) +
                  "x" + std::to_string(cols) + " matrix belongs");
  }
  const YAML::Node data = m["data"];
  if (!data.IsSequence()) yaml_fail(where, k + ".data", "expected a list, got " + yaml_shown(data));
  if (data.size() != static_cast<std::size_t>(rows * cols)) {
    yaml_fail(where, k + ".data",
              std::to_string(data.size()) + " numbers for a " + std::to_string(rows) + "x" +
                  std::to_string(cols) + " matrix");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < data.size(); ++i) {
    values.push_back(
        yaml_number(data[i], where, k + ".data[" + std::to_string(i) + "]", -limit, limit));
  }
  return values;
}

// The lens: plumb_bob's five coefficients (k1 k2 t1 t2 k3), or none.
vision::LensDistortion parse_distortion(const YAML::Node& root, const std::string& where) {
  const std::string model = root["distortion_model"]
                                ? yaml_string(root["distortion_model"], where, "distortion_model")
                                : std::string();
  vision::LensDistortion d;
  if (model == "plumb_bob") {
    // Beyond this a coefficient is no camera's: a k1 of -2 folds the image 0.41 focal lengths
    // off the axis.
    constexpr double kMaxCoefficient = 2.0;
    const std::vector<double> k =
        info_matrix(root, "distortion_coefficients", 1, 5, where, kMaxCoefficient);
    d = {static_cast<float>(k[0]), static_cast<float>(k[1]), static_cast<float>(k[2]),
         static_cast<float>(k[3]), static_cast<float>(k[4])};
  } else if (model == "none" || model.empty()) {
    // No model: coefficients, if listed, must not claim a lens.
    const YAML::Node k = root["distortion_coefficients"];
    const YAML::Node data = k && k.IsMap() ? k["data"] : YAML::Node();
    if (data && (!data.IsSequence() || data.size() != 0)) {
      yaml_fail(where, "distortion_coefficients",
                "given with distortion_model '" + model + "' (plumb_bob takes k1 k2 t1 t2 k3)");
    }
  } else {
    yaml_fail(where, "distortion_model",
              "'" + model + "' is not supported (plumb_bob, or none for a pinhole)");
  }
  return d;
}

// Every pixel of the image must undistort: a calibration whose model folds over inside the
// image is not this camera's (checked along the edges and every 8th row).
void check_lens(const vision::CameraIntrinsics& in, const std::string& where) {
  if (in.distortion.none()) return;
  const auto folds_at = [&](int u, int v) {
    Eigen::Vector2f ideal;
    if (vision::pixel_to_normalized(in, static_cast<float>(u), static_cast<float>(v), ideal)) {
      return;
    }
    yaml_fail(where, "distortion_coefficients",
              "the lens model folds over inside the image (at pixel " + std::to_string(u) + ", " +
                  std::to_string(v) + "): not a calibration of this camera");
  };
  const int w = in.width_px, h = in.height_px;
  for (int v = 0; v < h; ++v) {
    const bool edge_row = v == 0 || v == h - 1;
    for (int u = 0; u < w; u += (edge_row || v % 8 == 0) ? 1 : w - 1) folds_at(u, v);
  }
}

// A ROS camera_info file (the camera's form 2): size, camera matrix, distortion; the
// rectification and projection matrices are checked but not used (they describe the rectified
// image, and the vision measures the raw one).
void parse_camera_info(const YAML::Node& root, const std::string& where, CameraConfig& c) {
  if (root["camera_name"]) c.name = yaml_string(root["camera_name"], where, "camera_name");
  const double w = number(root, "image_width", where, true, 0);
  const double h = number(root, "image_height", where, true, 0);
  set_size(w, h, "image_width/image_height", where, c.intrinsics);
  const std::vector<double> k = info_matrix(root, "camera_matrix", 3, 3, where);
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0) {
    yaml_fail(where, "camera_matrix",
              "expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew), got a different matrix");
  }
  if (!(k[0] > 0.0) || !(k[4] > 0.0)) {
    yaml_fail(where, "camera_matrix", "fx and fy (data[0], data[4]) must be positive");
  }
  check_focal(k[0], w, "camera_matrix fx", where);
  check_focal(k[4], h, "camera_matrix fy", where);
  if (std::fabs(k[2]) > 2 * w || std::fabs(k[5]) > 2 * h) {
    yaml_fail(where, "camera_matrix", "the principal point (cx, cy) lies far outside the image");
  }
  c.intrinsics.fx_px = static_cast<float>(k[0]);
  c.intrinsics.fy_px = static_cast<float>(k[4]);
  c.intrinsics.cx_px = static_cast<float>(k[2]);
  c.intrinsics.cy_px = static_cast<float>(k[5]);
  c.intrinsics.distortion = parse_distortion(root, where);
  if (root["rectification_matrix"]) (void)info_matrix(root, "rectification_matrix", 3, 3, where);
  if (root["projection_matrix"]) (void)info_matrix(root, "projection_matrix", 3, 4, where);
  check_lens(c.intrinsics, where);
}

// Stride's mount keys.
void parse_mount(const YAML::Node& m, const std::string& where, CameraMount& mount) {
  if (!m.IsMap()) throw Error(where + ": mount: expected a map");
  const std::string mw = where + ": mount";
  mount.x_m = static_cast<float>(number(m, "x_m", mw, false, 0.0, kMaxMountOffsetM));
  mount.y_m = static_cast<float>(number(m, "y_m", mw, false, 0.0, kMaxMountOffsetM));
  mount.height_m = static_cast<float>(number(m, "height_m", mw, true, 0.0, kMaxMountOffsetM));
  mount.yaw_deg = static_cast<float>(number(m, "yaw_deg", mw, false, 0.0, kMaxMountAngleDeg));
  mount.pitch_down_deg =
      static_cast<float>(number(m, "pitch_down_deg", mw, true, 0.0, kMaxMountAngleDeg));
  mount.roll_deg = static_cast<float>(number(m, "roll_deg", mw, false, 0.0, kMaxMountAngleDeg));
  if (mount.height_m <= 0.0f) throw Error(where + ": mount.height_m must be positive");
  if (mount.pitch_down_deg <= 0.0f || mount.pitch_down_deg >= 90.0f) {
    throw Error(where + ": mount.pitch_down_deg must lie in (0, 90) to see the floor");
  }
}

constexpr const char* kPinholeKeys[] = {"width_px", "height_px", "fx_px",
                                        "fy_px",    "cx_px",     "cy_px"};
constexpr const char* kCameraInfoKeys[] = {"image_width",
                                           "image_height",
                                           "camera_matrix",
                                           "distortion_model",
                                           "distortion_coefficients",
                                           "rectification_matrix",
                                           "projection_matrix"};

// The first of `keys` that `root` holds, or nullptr.
template <std::size_t N>
const char* first_key(const YAML::Node& root, const char* const (&keys)[N]) {
  for (const char* key : keys) {
    if (root[key]) return key;
  }
  return nullptr;
}

// A camera_info file named by a stride camera file at `where`.
CameraConfig load_referenced_camera_info(const YAML::Node& ref, const std::string& where) {
  const std::string name = yaml_string(ref, where, "camera_info");
  const std::filesystem::path p(name);
  const std::string path =
      p.is_absolute() ? name : (std::filesystem::path(where).parent_path() / p).string();
  std::string text;
  try {
    text = read_file(path);
  } catch (const Error& e) {
    yaml_fail(where, "camera_info", e.what());
  }
  return yaml_guarded(path, [&] {
    const YAML::Node root = parse_yaml_text(text, path);
    if (!root.IsMap() || !root["camera_matrix"]) {
      throw Error(path + ": not a ROS camera_info file (no camera_matrix), named by " + where +
                  ": camera_info");
    }
    CameraConfig c;
    c.name = "camera";
    parse_camera_info(root, path, c);
    return c;
  });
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
    const char* pinhole = first_key(root, kPinholeKeys);
    const char* info = first_key(root, kCameraInfoKeys);
    CameraConfig c;
    if (root["camera_info"]) {
      // Form 3: the intrinsics from the named camera_info file, the mount from here.
      if (const char* key = pinhole ? pinhole : info) {
        yaml_fail(where, key, "the intrinsics come from camera_info: give them there, not here");
      }
      c = load_referenced_camera_info(root["camera_info"], where);
    } else if (info) {
      // Form 2: a camera_info file itself.
      if (pinhole) {
        yaml_fail(where, pinhole,
                  std::string("stride's pinhole key in a ROS camera_info file (") + info + ")");
      }
      c.name = "camera";
      parse_camera_info(root, where, c);
    } else {
      c.name = "camera";
      parse_pinhole(root, where, c);
    }
    if (root["name"]) c.name = yaml_string(root["name"], where, "name");
    if (root["mount"]) parse_mount(root["mount"], where, c.mount);
    return c;
  });
}

CameraConfig load_camera_config(const std::string& path) {
  return parse_camera_config(read_file(path), path);
}

}  // namespace stride::host
