#include "marathon/auto_colors.h"

#include <filesystem>
#include <vector>

#include "stride/config.h"
#include "stride/hal/camera.h"
#include "stride/host/auto_calibrate.h"
#include "stride/host/cli.h"
#include "stride/host/error.h"

namespace stride::sim {

std::string calibrate_colors_on_the_spot(SimCamera& camera, const std::string& base_colors_path,
                                         const std::string& out_dir,
                                         nlohmann::ordered_json& report) {
  std::vector<host::CalibrationFrame> frames;
  std::vector<std::uint8_t> bytes(config::kMaxImagePixels * 3);
  for (int k = 0; k < kAutoColorFrames; ++k) {
    hal::FrameBuffer frame{bytes.data(), bytes.size()};
    if (camera.grab(frame) != Status::kOk) throw host::Error("--auto-colors: no camera frame");
    frames.push_back({camera.last_image().clone(), "frame " + std::to_string(k)});
  }
  const host::AutoCalibration result =
      host::auto_calibrate(frames, host::load_color_config(base_colors_path));
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw host::Error(out_dir + ": cannot create (" + error.message() + ")");
  const std::string path = out_dir + "/auto_colors.yaml";
  host::write_file_atomically(
      path, host::color_config_yaml(result.colors,
                                    "Colours calibrated on the spot by `stride-sim marathon "
                                    "--auto-colors` from the standing robot's first frames"));
  report = result.report;
  report["colors_file"] = path;
  return path;
}

}  // namespace stride::sim
