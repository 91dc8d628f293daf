// The gap marker of one frame, found with a colour configuration's marker colours: the host's
// one call of the core's marker detector for tools and tests that hold a whole image.
#pragma once

#include <string>

#include "stride/host/color_config.h"
#include "stride/vision/image.h"
#include "stride/vision/marker_detector.h"

namespace stride::host {

/// The marker in `image` (vision::detect_marker) with the "marker_dark" and "marker_light"
/// colours of `colors`. Throws Error naming `colors_path` when either colour is missing or the
/// core rejects the colours, and `image_name` when the detector rejects the image or it holds
/// more blobs or runs than the core's capacities.
vision::MarkerResult find_marker(const ColorConfigFile& colors, const vision::ImageView& image,
                                 const std::string& colors_path, const std::string& image_name);

}  // namespace stride::host
