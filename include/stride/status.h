// Errors are values in the core: every fallible call returns a Status, and leaves its outputs
// untouched on failure. Recoverable events can also be reported to an optional hook (telemetry,
// or a test fixture that fails on anything unexpected).
#pragma once

#include <cstdint>

namespace stride {

enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument,   // a parameter or config is malformed or contradictory
  kOutOfRange,        // a value lies outside its documented range
  kCapacityExceeded,  // a fixed-size container would overflow (never dropped silently)
  kUnreachable,       // a kinematic or planning target cannot be reached
  kNotSupported,      // a device or back-end does not offer this feature
  kTimeout,           // a device did not answer in time
  kIoError,           // a device or link failed
  kCorrupt,           // received data failed its integrity check
};

/// Short, stable name of a status ("ok", "invalid_argument", ...), for logs and JSON.
constexpr const char* to_string(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid_argument";
    case Status::kOutOfRange: return "out_of_range";
    case Status::kCapacityExceeded: return "capacity_exceeded";
    case Status::kUnreachable: return "unreachable";
    case Status::kNotSupported: return "not_supported";
    case Status::kTimeout: return "timeout";
    case Status::kIoError: return "io_error";
    case Status::kCorrupt: return "corrupt";
  }
  return "unknown";
}

constexpr bool ok(Status status) { return status == Status::kOk; }

/// Called with every error the core reports through report_error(); `where` is a static string.
using ErrorHook = void (*)(Status status, const char* where);

namespace detail {
inline ErrorHook g_error_hook = nullptr;  // constant-initialised: no guard, no heap
}

/// Installs the hook (nullptr removes it). Not thread-safe: set it once at start-up.
inline void set_error_hook(ErrorHook hook) { detail::g_error_hook = hook; }

/// Reports `status` to the hook, if any, and returns it, so `return report_error(...)` reads well.
inline Status report_error(Status status, const char* where) {
  if (detail::g_error_hook != nullptr) detail::g_error_hook(status, where);
  return status;
}

}  // namespace stride
