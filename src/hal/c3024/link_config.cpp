#include "stride/hal/c3024/link_config.h"

namespace stride::hal::c3024 {

bool valid(const LinkConfig& config) {
  constexpr std::array<std::uint32_t, 12> kBauds = {1200,  2400,   4800,   9600,   19200,  38400,
                                                    57600, 115200, 230400, 460800, 500000, 1000000};
  bool baud_ok = false;
  for (const std::uint32_t baud : kBauds) baud_ok = baud_ok || baud == config.baud;
  const bool kind_ok = config.kind == LinkKind::kMotionCode || config.kind == LinkKind::kStreaming;
  return baud_ok && kind_ok && config.reply_timeout_ms >= 1 && config.reply_timeout_ms <= 10000 &&
         config.write_timeout_ms >= 1 && config.write_timeout_ms <= 10000 && config.retries <= 10;
}

}  // namespace stride::hal::c3024
