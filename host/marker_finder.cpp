#include "stride/host/marker_finder.h"

#include <memory>

#include "stride/host/error.h"

namespace stride::host {

vision::MarkerResult find_marker(const ColorConfigFile& colors, const vision::ImageView& image,
                                 const std::string& colors_path, const std::string& image_name) {
  vision::MarkerParams params;
  params.dark_color = static_cast<std::uint8_t>(colors.index_of("marker_dark", colors_path));
  params.light_color = static_cast<std::uint8_t>(colors.index_of("marker_light", colors_path));
  vision::ColorTable table;
  make_color_table(colors, colors_path, table);
  auto work = std::make_unique<vision::MarkerWork>();  // large: on the heap, not the stack
  vision::MarkerResult marker;
  const Status status = vision::detect_marker(table, colors.config, image, params, *work, marker);
  if (status == Status::kCapacityExceeded) {
    throw Error(image_name + ": too many blobs or runs for the core's capacities");
  }
  if (!ok(status)) throw Error(image_name + ": the marker detector rejected the image");
  return marker;
}

}  // namespace stride::host
