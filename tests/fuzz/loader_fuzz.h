// Fuzz harnesses of the host loaders, shared by the libFuzzer targets (fuzz preset) and the
// replay test of the normal suite. Each takes arbitrary bytes as a file's contents: a refusal
// must be a host::Error (the one line a tool prints); any other exception, a crash or a
// sanitizer finding is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace stride::fuzz {

using Harness = void (*)(const std::uint8_t* data, std::size_t size);

void color_config(const std::uint8_t* data, std::size_t size);
void camera_config(const std::uint8_t* data, std::size_t size);
void c3024_config(const std::uint8_t* data, std::size_t size);
void motion_library(const std::uint8_t* data, std::size_t size);
void marathon_params(const std::uint8_t* data, std::size_t size);
/// The track's YAML, then its law check and geometry (the sampling loops over its length).
void track(const std::uint8_t* data, std::size_t size);
/// A URDF through urdfdom and the simulator's loader, then one step of ODE on the model.
void urdf(const std::uint8_t* data, std::size_t size);
/// An LCM event log, then every event decoded as its channel's stride type.
void lcm_log(const std::uint8_t* data, std::size_t size);
/// PNG, JPEG or PPM through OpenCV (host::decode_image_rgb) and stride-robot's own PPM reader.
void image(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  // also the folder of its seed corpus, tests/data/fuzz/NAME
  Harness run;
};

/// Every loader harness, by name.
const std::vector<Target>& loader_targets();

}  // namespace stride::fuzz
