// Camera model files in their three forms: stride's pinhole, a ROS camera_info file, and
// stride's file naming a camera_info file; every bad value is one line naming the file and key.
#include "stride/host/camera_config.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "stride/host/error.h"

namespace stride::host {
namespace {

const std::string kCameras = std::string(STRIDE_SOURCE_DIR) + "/data/cameras";

const char* const kInfo = R"(image_width: 320
image_height: 240
camera_name: test_cam
camera_matrix:
  rows: 3
  cols: 3
  data: [200.0, 0, 160.5, 0, 201.0, 119.0, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.25, 0.08, 0.001, -0.002, 0.01]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [200.0, 0, 160.5, 0, 0, 201.0, 119.0, 0, 0, 0, 1, 0]
)";

// kInfo with its first `from` replaced by `to` (which must be there).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kInfo;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_camera_config(text, "c.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CameraConfig, ShippedPinholeLoadsWithoutDistortion) {
  const CameraConfig c = load_camera_config(kCameras + "/pro5000.yaml");
  EXPECT_EQ(c.name, "pro5000");
  EXPECT_FLOAT_EQ(c.intrinsics.fx_px, 686.2f);
  EXPECT_TRUE(c.intrinsics.distortion.none());
  EXPECT_FLOAT_EQ(c.mount.pitch_down_deg, 35.0f);
}

TEST(CameraConfig, CameraInfoGivesIntrinsicsDistortionAndTheNominalMount) {
  const CameraConfig c = parse_camera_config(kInfo, "c.yaml");
  EXPECT_EQ(c.name, "test_cam");
  EXPECT_EQ(c.intrinsics.width_px, 320);
  EXPECT_EQ(c.intrinsics.height_px, 240);
  EXPECT_FLOAT_EQ(c.intrinsics.fx_px, 200.0f);
  EXPECT_FLOAT_EQ(c.intrinsics.fy_px, 201.0f);
  EXPECT_FLOAT_EQ(c.intrinsics.cx_px, 160.5f);
  EXPECT_FLOAT_EQ(c.intrinsics.cy_px, 119.0f);
  const vision::LensDistortion& d = c.intrinsics.distortion;
  EXPECT_FLOAT_EQ(d.k1, -0.25f);
  EXPECT_FLOAT_EQ(d.k2, 0.08f);
  EXPECT_FLOAT_EQ(d.p1, 0.001f);
  EXPECT_FLOAT_EQ(d.p2, -0.002f);
  EXPECT_FLOAT_EQ(d.k3, 0.01f);
  const CameraMount nominal;
  EXPECT_EQ(c.mount.height_m, nominal.height_m);
  EXPECT_EQ(c.mount.pitch_down_deg, nominal.pitch_down_deg);
  // Scaling keeps the lens: its coefficients act on normalised coordinates.
  const vision::CameraIntrinsics half = c.scaled_to(160, 120);
  EXPECT_FLOAT_EQ(half.fx_px, 100.0f);
  EXPECT_EQ(half.distortion.k1, d.k1);
  EXPECT_EQ(half.distortion.k3, d.k3);
}

TEST(CameraConfig, NoDistortionModelIsAPinhole) {
  for (const char* model : {"none", "''"}) {
    const std::string claimed =
        edited("distortion_model: plumb_bob", std::string("distortion_model: ") + model);
    const std::string pinhole = edited(
        "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n"
        "  data: [-0.25, 0.08, 0.001, -0.002, 0.01]",
        std::string("distortion_model: ") + model +
            "\ndistortion_coefficients:\n  rows: 1\n  cols: 0\n  data: []");
    EXPECT_TRUE(parse_camera_config(pinhole, "c.yaml").intrinsics.distortion.none()) << model;
    // Coefficients under no model claim a lens the model denies.
    EXPECT_EQ(error_of(claimed).rfind("c.yaml: distortion_coefficients: given with", 0), 0u)
        << error_of(claimed);
  }
}

TEST(CameraConfig, ShippedCameraInfoAndItsReferenceAgree) {
  const CameraConfig info = load_camera_config(kCameras + "/pro5000-barrel-info.yaml");
  const CameraConfig ours = load_camera_config(kCameras + "/pro5000-barrel.yaml");
  const CameraConfig pinhole = load_camera_config(kCameras + "/pro5000.yaml");
  EXPECT_EQ(ours.name, "pro5000_barrel");
  for (const CameraConfig* c : {&info, &ours}) {
    EXPECT_EQ(c->intrinsics.fx_px, pinhole.intrinsics.fx_px);
    EXPECT_EQ(c->intrinsics.cx_px, pinhole.intrinsics.cx_px);
    EXPECT_FLOAT_EQ(c->intrinsics.distortion.k1, -0.25f);
    EXPECT_FLOAT_EQ(c->intrinsics.distortion.k2, 0.08f);
  }
  EXPECT_FLOAT_EQ(ours.mount.height_m, 0.40f);
  EXPECT_FLOAT_EQ(ours.mount.pitch_down_deg, 35.0f);
}

TEST(CameraConfig, ReferenceResolvesBesideTheFileAndKeepsItsMount) {
  char dir_template[] = "/tmp/camera_config_testXXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string dir = dir_template;
  std::ofstream(dir + "/info.yaml") << kInfo;
  std::ofstream(dir + "/cam.yaml") << "camera_info: info.yaml\n"
                                      "mount: {height_m: 0.3, pitch_down_deg: 20}\n";
  std::ofstream(dir + "/both.yaml") << "camera_info: info.yaml\nfx_px: 100\n";
  std::ofstream(dir + "/pinhole.yaml") << "camera_info: cam.yaml\n";
  const CameraConfig c = load_camera_config(dir + "/cam.yaml");
  EXPECT_FLOAT_EQ(c.intrinsics.fx_px, 200.0f);
  EXPECT_FLOAT_EQ(c.intrinsics.distortion.k1, -0.25f);
  EXPECT_FLOAT_EQ(c.mount.height_m, 0.3f);
  EXPECT_FLOAT_EQ(c.mount.pitch_down_deg, 20.0f);
  const auto message = [](const std::string& path) {
    try {
      (void)load_camera_config(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message(dir + "/both.yaml"),
            dir +
                "/both.yaml: fx_px: the intrinsics come from camera_info: give them there, "
                "not here");
  EXPECT_NE(message(dir + "/pinhole.yaml").find(dir + "/cam.yaml: not a ROS camera_info file"),
            std::string::npos)
      << message(dir + "/pinhole.yaml");
  std::ofstream(dir + "/gone.yaml") << "camera_info: nowhere.yaml\n";
  EXPECT_EQ(message(dir + "/gone.yaml")
                .rfind(dir + "/gone.yaml: camera_info: " + dir + "/nowhere.yaml", 0),
            0u)
      << message(dir + "/gone.yaml");
  for (const char* name : {"info.yaml", "cam.yaml", "both.yaml", "pinhole.yaml", "gone.yaml"}) {
    std::remove((dir + "/" + name).c_str());
  }
  rmdir(dir.c_str());
}

struct BadCase {
  const char* from;
  const char* to;
  const char* message;  // the start of the one error line
};

TEST(CameraConfig, BadCameraInfoIsOneLineNamingTheKey) {
  const BadCase cases[] = {
      {"data: [200.0, 0, 160.5", "data: [.nan, 0, 160.5",
       "c.yaml: camera_matrix.data[0]: '.nan' is not a finite number"},
      {"data: [200.0, 0, 160.5", "data: [-200.0, 0, 160.5",
       "c.yaml: camera_matrix: fx and fy (data[0], data[4]) must be positive"},
      {"data: [200.0, 0, 160.5", "data: [0, 0, 160.5",
       "c.yaml: camera_matrix: fx and fy (data[0], data[4]) must be positive"},
      {"data: [200.0, 0, 160.5", "data: [200.0, 1, 160.5",
       "c.yaml: camera_matrix: expected [fx 0 cx; 0 fy cy; 0 0 1]"},
      {"data: [200.0, 0, 160.5, 0, 201.0, 119.0, 0, 0, 1]", "data: [200.0, 0, 160.5]",
       "c.yaml: camera_matrix.data: 3 numbers for a 3x3 matrix"},
      {"  rows: 3\n  cols: 3\n  data: [200.0", "  rows: 2\n  cols: 3\n  data: [200.0",
       "c.yaml: camera_matrix: 2x3 where a 3x3 matrix belongs"},
      {"cols: 5", "cols: 4", "c.yaml: distortion_coefficients: 1x4 where a 1x5 matrix belongs"},
      {"plumb_bob", "rational_polynomial",
       "c.yaml: distortion_model: 'rational_polynomial' is not supported"},
      {"plumb_bob", "equidistant", "c.yaml: distortion_model: 'equidistant' is not supported"},
      {"[-0.25, 0.08,", "[-0.25, .inf,",
       "c.yaml: distortion_coefficients.data[1]: '.inf' is not a finite number"},
      {"[-0.25, 0.08,", "[-7, 0.08,", "c.yaml: distortion_coefficients.data[0]: -7 is out of"},
      {"[-0.25, 0.08,", "[-1.5, 0.08,",
       "c.yaml: distortion_coefficients: the lens model folds over inside the image"},
      {"  cols: 4\n", "  cols: 3\n", "c.yaml: projection_matrix: 3x3 where a 3x4 matrix belongs"},
      {"rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]",
       "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0]",
       "c.yaml: rectification_matrix.data: 8 numbers for a 3x3 matrix"},
      {"image_width: 320", "image_width: 320.5",
       "c.yaml: image_width/image_height must be integers"},
      {"image_width: 320", "width_px: 320",
       "c.yaml: width_px: stride's pinhole key in a ROS camera_info file"},
      {"camera_matrix:\n  rows: 3\n  cols: 3\n  data: [200.0, 0, 160.5, 0, 201.0, 119.0, 0, 0, 1]",
       "camera_matrix: [200.0, 0, 160.5]", "c.yaml: camera_matrix: expected a map"},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(edited(c.from, c.to));
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << c.to << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace stride::host
