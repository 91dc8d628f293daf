// ZMP preview control: the cart-table ZMP of the planned COM tracks a stepping reference.
#include "stride/gait/zmp_preview.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core_errors.h"

namespace stride::gait {
namespace {

class ZmpPreviewTest : public test::CoreTest {};

constexpr float kPeriod = 0.01f;
constexpr float kHeight = 0.22f;

TEST_F(ZmpPreviewTest, GainsConvergeAndDecay) {
  PreviewGains gains;
  ASSERT_EQ(compute_preview_gains(kPeriod, kHeight, 1.0f, 1e-6f, 100, gains), Status::kOk);
  EXPECT_GT(gains.ks, 0.0f);
  // Far-future references matter less: the preview gains decay towards zero.
  EXPECT_LT(std::fabs(gains.gp[99]), 0.01f * std::fabs(gains.gp[0]));
  PreviewGains untouched;
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(compute_preview_gains(0.0f, kHeight, 1.0f, 1e-6f, 100, untouched),
            Status::kInvalidArgument);
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(compute_preview_gains(kPeriod, kHeight, 1.0f, 1e-6f, kMaxPreviewSteps + 1, untouched),
            Status::kInvalidArgument);
  EXPECT_EQ(untouched.preview_steps, 0u);
}

TEST_F(ZmpPreviewTest, TracksAlternatingSupportWithSmallError) {
  PreviewGains gains;
  ASSERT_EQ(compute_preview_gains(kPeriod, kHeight, 1.0f, 1e-6f, 100, gains), Status::kOk);
  constexpr std::size_t kCount = 400;
  std::array<float, kCount> ref{}, com{}, zmp{};
  // Lateral ZMP: centre, then 0.5 s on each foot (+-0.037 m) alternately, then centre.
  for (std::size_t k = 0; k < kCount; ++k) {
    const float t = static_cast<float>(k) * kPeriod;
    if (t < 0.5f || t >= 3.0f) {
      ref[k] = 0.0f;
    } else {
      ref[k] = (static_cast<int>((t - 0.5f) / 0.5f) % 2 == 0) ? -0.037f : 0.037f;
    }
  }
  ASSERT_EQ(preview_track(gains, ref.data(), kCount, com.data(), nullptr, nullptr), Status::kOk);
  ASSERT_EQ(cart_table_zmp(com.data(), kCount, kPeriod, kHeight, zmp.data()), Status::kOk);
  float worst_far_from_switch = 0.0f;
  for (std::size_t k = 10; k + 10 < kCount; ++k) {  // the first samples: the start-up kick
    // Away from the reference's jumps (it is a step; the ZMP moves within 0.15 s).
    bool near_jump = false;
    for (std::size_t d = 0; d <= 15 && !near_jump; ++d) {
      if (k + d < kCount && k >= d) {
        near_jump = ref[k + d] != ref[k] || ref[k - d] != ref[k];
      }
    }
    if (!near_jump)
      worst_far_from_switch = std::fmax(worst_far_from_switch, std::fabs(zmp[k] - ref[k]));
  }
  EXPECT_LT(worst_far_from_switch, 0.003f);
  // The COM sways less than the feet and ends at rest in the centre.
  float sway = 0.0f;
  for (float x : com) sway = std::fmax(sway, std::fabs(x));
  EXPECT_LT(sway, 0.037f);
  EXPECT_GT(sway, 0.005f);
  EXPECT_NEAR(com[kCount - 1], 0.0f, 0.002f);
}

TEST_F(ZmpPreviewTest, CartTableZmpOfAParabola) {
  // x = 0.5 a t^2: x'' = a everywhere, so p = x - z a / g exactly (central differences).
  constexpr std::size_t kCount = 50;
  std::array<float, kCount> com{}, zmp{};
  const float accel = 0.8f;
  for (std::size_t k = 0; k < kCount; ++k) {
    const float t = static_cast<float>(k) * kPeriod;
    com[k] = 0.5f * accel * t * t;
  }
  ASSERT_EQ(cart_table_zmp(com.data(), kCount, kPeriod, kHeight, zmp.data()), Status::kOk);
  for (std::size_t k = 0; k < kCount; ++k) {
    EXPECT_NEAR(zmp[k], com[k] - kHeight * accel / kGravity, 1e-4f) << k;
  }
  expect_core_error(Status::kInvalidArgument);
  EXPECT_EQ(cart_table_zmp(com.data(), 2, kPeriod, kHeight, zmp.data()), Status::kInvalidArgument);
}

}  // namespace
}  // namespace stride::gait
