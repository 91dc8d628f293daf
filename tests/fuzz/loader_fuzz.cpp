#include "loader_fuzz.h"

#include "image_sequence_camera.h"
#include "log_reader.h"
#include "robot/urdf_loader.h"
#include "stride/host/c3024_config.h"
#include "stride/host/camera_config.h"
#include "stride/host/color_config.h"
#include "stride/host/error.h"
#include "stride/host/image_io.h"
#include "stride/host/marathon_params.h"
#include "stride/host/motion_library.h"
#include "track/track.h"
#include "world/simulation.h"

namespace stride::fuzz {
namespace {

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `load`; a host::Error is the expected refusal of bad input.
template <class Load>
void refused_or_loaded(Load&& load) {
  try {
    load();
  } catch (const host::Error&) {
  }
}

}  // namespace

void color_config(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] { (void)host::parse_color_config(text_of(data, size), "fuzz.yaml"); });
}

void camera_config(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] {
    const host::CameraConfig camera = host::parse_camera_config(text_of(data, size), "fuzz.yaml");
    (void)camera.pose();
    (void)camera.scaled_to(320, 240);
  });
}

void c3024_config(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] { (void)host::parse_c3024_settings(text_of(data, size), "fuzz.yaml"); });
}

void motion_library(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] {
    const auto library = host::parse_motion_library(text_of(data, size), "fuzz.yaml");
    // What loads writes back and loads again.
    (void)host::parse_motion_library(host::motion_library_to_yaml(*library), "again.yaml");
  });
}

void marathon_params(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] { (void)host::parse_marathon_params(text_of(data, size), "fuzz.yaml"); });
}

void track(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] {
    const sim::Track track = sim::Track::from_yaml(text_of(data, size), "fuzz.yaml");
    (void)track.check_laws();
    (void)track.bounds(0.5);
    (void)track.project(0.3, -0.2);
    (void)track.pose_at(0.5 * track.length_m());
  });
}

void urdf(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] {
    const sim::RobotModel model = sim::parse_urdf(text_of(data, size), "fuzz.urdf", "/nonexistent");
    sim::Simulation simulation(model);
    simulation.step();
  });
}

void lcm_log(const std::uint8_t* data, std::size_t size) {
  refused_or_loaded([&] {
    const log::Log read = log::parse_log(text_of(data, size), "fuzz.lcm");
    (void)log::log_warnings(read, "fuzz.lcm");
    for (const log::Event& event : read.events) {
      log::Row row;
      (void)log::decode_row(event.channel, event, row);
    }
  });
}

void image(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = text_of(data, size);
  refused_or_loaded([&] { (void)host::decode_image_rgb(bytes, "fuzz.png"); });
  refused_or_loaded([&] { (void)robot::parse_ppm(bytes, "fuzz.ppm"); });
}

const std::vector<Target>& loader_targets() {
  static const std::vector<Target> targets = {{"color_config", color_config},
                                              {"camera_config", camera_config},
                                              {"c3024_config", c3024_config},
                                              {"motion_library", motion_library},
                                              {"marathon_params", marathon_params},
                                              {"track", track},
                                              {"urdf", urdf},
                                              {"lcm_log", lcm_log},
                                              {"image", image}};
  return targets;
}

}  // namespace stride::fuzz

#ifdef STRIDE_FUZZ_TARGET
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stride::fuzz::STRIDE_FUZZ_TARGET(data, size);
  return 0;
}
#endif
