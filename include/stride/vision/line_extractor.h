// Line extraction for the marathon: from the line's blob, the centre of the line in each image
// row, straight fits of its near (lower) and far (upper) halves, and, with the pinhole camera of
// camera_model.h, the line on the floor: lateral offset d, heading and the curve angle alpha.
//
// Ground frame of the result: the camera's foot point on the floor is the origin, x forward along
// the camera's yaw, y to the left. d_m > 0: the line's centre passes to the robot's left;
// heading_deg > 0: the near line runs ahead to the left; alpha_deg = far heading - near heading
// (> 0: the line curves to the left).
#pragma once

#include <cstdint>

#include "stride/status.h"
#include "stride/vision/camera_model.h"
#include "stride/vision/image.h"
#include "stride/vision/seed_fill.h"

namespace stride::vision {

/// A straight fit u = u0_px + du_dv * v over image rows [v_min, v_max].
struct ImageLineFit {
  float u0_px = 0.0f;
  float du_dv = 0.0f;
  float v_min_px = 0.0f;
  float v_max_px = 0.0f;
  std::uint16_t points = 0;
};

/// A straight fit on the floor, y = y0_m + dy_dx * x (camera foot frame).
struct GroundLineFit {
  float y0_m = 0.0f;
  float dy_dx = 0.0f;
  std::uint16_t points = 0;
};

/// What the line extraction found.
struct LineResult {
  bool found = false;      ///< at least min_points centre points in each half
  ImageLineFit near_fit;   ///< lower half of the blob's rows (closer to the robot)
  ImageLineFit far_fit;    ///< upper half
  bool on_ground = false;  ///< a camera model was given and every fit point hit the floor
  GroundLineFit near_ground;
  GroundLineFit far_ground;
  float d_m = 0.0f;          ///< signed perpendicular distance from the origin to the near line
  float heading_deg = 0.0f;  ///< direction of the near line, from +x, left positive
  float alpha_deg = 0.0f;    ///< far heading minus near heading
};

/// Line-extraction tuning.
struct LineParams {
  int min_points = 3;  ///< centre points needed in each half
  int max_gap_px = 6;  ///< a row's run of mask pixels goes on across holes this wide
};

/// The camera the ground figures use (nullptr members: image-space fit only).
struct LineCamera {
  const CameraIntrinsics* intrinsics = nullptr;
  const CameraPose* pose = nullptr;
};

/// Extracts the line of `blob` from `mask` (the blob colour's grow mask). In each row of the
/// blob's box the longest run of mask pixels (across holes of up to max_gap_px) gives one
/// centre point. kInvalidArgument for an empty mask, a blob outside it or bad params.
Status extract_line(const MaskView& mask, const Blob& blob, const LineParams& params,
                    const LineCamera& camera, LineResult& out);

}  // namespace stride::vision
