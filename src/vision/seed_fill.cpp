#include "stride/vision/seed_fill.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace stride::vision {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr std::uint16_t kNoSeed = 0xFFFFu;

inline int lowest_bit(std::uint32_t v) { return __builtin_ctz(v); }

inline std::uint32_t find(Run* runs, std::uint32_t i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;  // path halving; parents only decrease
    i = runs[i].parent;
  }
  return i;
}

inline void unite(Run* runs, std::uint32_t a, std::uint32_t b) {
  a = find(runs, a);
  b = find(runs, b);
  if (a == b) return;
  if (a < b) {
    runs[b].parent = a;
  } else {
    runs[a].parent = b;
  }
}

inline std::uint64_t sum_squares(std::uint64_t n) { return n * (n + 1) * (2 * n + 1) / 6; }

// The scan, generic over where a row's masks come from.
class Scanner {
 public:
  Scanner(const ColorConfig& cfg, SeedFillWork& work, int width)
      : work_(work), width_(width), reach_(cfg.connectivity == Connectivity::kEight ? 1 : 0) {
    for (std::size_t c = 0; c < config::kMaxColors; ++c) prev_head_[c] = kNone;
  }

  // Cuts row y into runs and joins them to the row above. False when the run buffer is full.
  bool row(const std::uint32_t* masks, int y) {
    for (std::size_t c = 0; c < config::kMaxColors; ++c) {
      cur_head_[c] = kNone;
      cur_tail_[c] = kNone;
      scan_[c] = prev_head_[c];
    }
    // Only changes of the mask cost anything: a grow bit switching on or off opens or closes a
    // run, a seed bit switching on or off opens or closes a stretch of seed pixels inside it.
    std::uint32_t prev = 0;
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t m = masks[x];
      if (m == prev) continue;
      const std::uint32_t g = m & 0xFFFFu, pg = prev & 0xFFFFu;
      const std::uint32_t s = (m >> 16) & g, ps = (prev >> 16) & pg;
      for (std::uint32_t off = ps & ~s; off != 0; off &= off - 1) {
        const int c = lowest_bit(off);
        seeds_[c] = static_cast<std::uint16_t>(seeds_[c] + (x - seed_start_[c]));
      }
      for (std::uint32_t closed = pg & ~g; closed != 0; closed &= closed - 1) {
        if (!close(lowest_bit(closed), x - 1, y)) return false;
      }
      for (std::uint32_t opened = g & ~pg; opened != 0; opened &= opened - 1) {
        const int c = lowest_bit(opened);
        open_x_[c] = static_cast<std::uint16_t>(x);
        seeds_[c] = 0;
        first_seed_[c] = kNoSeed;
      }
      for (std::uint32_t on = s & ~ps; on != 0; on &= on - 1) {
        const int c = lowest_bit(on);
        seed_start_[c] = static_cast<std::uint16_t>(x);
        if (first_seed_[c] == kNoSeed) first_seed_[c] = static_cast<std::uint16_t>(x);
      }
      prev = (s << 16) | g;
    }
    const std::uint32_t pg = prev & 0xFFFFu;
    for (std::uint32_t on = (prev >> 16) & pg; on != 0; on &= on - 1) {
      const int c = lowest_bit(on);
      seeds_[c] = static_cast<std::uint16_t>(seeds_[c] + (width_ - seed_start_[c]));
    }
    for (std::uint32_t open = pg; open != 0; open &= open - 1) {
      if (!close(lowest_bit(open), width_ - 1, y)) return false;
    }
    for (std::size_t c = 0; c < config::kMaxColors; ++c) prev_head_[c] = cur_head_[c];
    return true;
  }

  std::uint32_t run_count() const { return count_; }

 private:
  bool close(int c, int x1, int y) {
    if (count_ >= config::kMaxRuns) return false;
    const std::uint32_t n = count_++;
    Run& r = work_.runs[n];
    r.x0 = open_x_[c];
    r.x1 = static_cast<std::uint16_t>(x1);
    r.y = static_cast<std::uint16_t>(y);
    r.n_seed = seeds_[c];
    r.first_seed_x = first_seed_[c];
    r.color = static_cast<std::uint8_t>(c);
    r.pad = 0;
    r.parent = n;
    r.next = kNone;
    r.acc_high = 0;
    r.acc_low = 0;
    if (cur_tail_[c] == kNone) {
      cur_head_[c] = n;
    } else {
      work_.runs[cur_tail_[c]].next = n;
    }
    cur_tail_[c] = n;
    // Join the runs of the row above that touch [x0 - reach, x1 + reach].
    const int lo = int{r.x0} - reach_, hi = x1 + reach_;
    std::uint32_t p = scan_[c];
    while (p != kNone && int{work_.runs[p].x1} < lo) p = work_.runs[p].next;
    scan_[c] = p;
    for (std::uint32_t q = p; q != kNone && int{work_.runs[q].x0} <= hi; q = work_.runs[q].next) {
      unite(work_.runs.data(), n, q);
    }
    return true;
  }

  SeedFillWork& work_;
  int width_;
  int reach_;
  std::uint32_t count_ = 0;
  std::uint32_t prev_head_[config::kMaxColors];
  std::uint32_t cur_head_[config::kMaxColors];
  std::uint32_t cur_tail_[config::kMaxColors];
  std::uint32_t scan_[config::kMaxColors];
  std::uint16_t open_x_[config::kMaxColors] = {};
  std::uint16_t seeds_[config::kMaxColors] = {};
  std::uint16_t first_seed_[config::kMaxColors] = {};
  std::uint16_t seed_start_[config::kMaxColors] = {};
};

// Turns the joined runs into blobs. `out` is written only when everything fits.
Status collect(const ColorConfig& cfg, Run* runs, std::uint32_t count, BlobList& out) {
  // Pass A: flatten (parents point to smaller indices, already flattened) and count.
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t p = runs[i].parent;
    p = runs[p].parent;
    runs[i].parent = p;
    runs[p].acc_high += 1u + runs[i].x1 - runs[i].x0;
    runs[p].acc_low += runs[i].n_seed;
  }
  // Pass B: a slot per listed blob, in scan order of the blobs' first runs.
  std::uint32_t listed = 0, noise = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    Run& r = runs[i];
    r.next = kNone;
    if (r.parent != i || r.acc_low == 0) continue;
    if (r.acc_high < cfg.min_blob) {
      ++noise;
      continue;
    }
    if (listed >= config::kMaxBlobs) return Status::kCapacityExceeded;
    r.next = listed++;
  }
  // Pass C: sums per blob.
  out.count = listed;
  out.noise_blobs = noise;
  out.runs = count;
  for (std::uint32_t k = 0; k < listed; ++k) out.blobs[k] = Blob{};
  for (std::uint32_t i = 0; i < count; ++i) {
    const Run& r = runs[i];
    const std::uint32_t slot = runs[r.parent].next;
    if (slot == kNone) continue;
    Blob& b = out.blobs[slot];
    const std::uint64_t len = 1u + r.x1 - r.x0, y = r.y;
    if (b.n_high == 0) {
      b.color = r.color;
      b.x0 = r.x0, b.x1 = r.x1, b.y0 = r.y, b.y1 = r.y;
    } else {
      if (r.x0 < b.x0) b.x0 = r.x0;
      if (r.x1 > b.x1) b.x1 = r.x1;
      if (r.y < b.y0) b.y0 = r.y;
      if (r.y > b.y1) b.y1 = r.y;
    }
    if (b.n_low == 0 && r.n_seed != 0) {
      b.seed_x = r.first_seed_x;
      b.seed_y = r.y;
    }
    b.n_high += static_cast<std::uint32_t>(len);
    b.n_low += r.n_seed;
    const std::uint64_t sx = (std::uint64_t{r.x0} + r.x1) * len / 2;
    b.sum_x += sx;
    b.sum_y += y * len;
    b.sum_xx += sum_squares(r.x1) - (r.x0 == 0 ? 0 : sum_squares(r.x0 - 1u));
    b.sum_yy += y * y * len;
    b.sum_xy += y * sx;
  }
  for (std::uint32_t k = 0; k < listed; ++k) {
    Blob& b = out.blobs[k];
    const float n = static_cast<float>(b.n_high);
    b.lambda = static_cast<float>(b.n_low) / n;
    b.accepted = lambda_accepts(cfg, b.n_high, b.lambda);
    b.cx_px = static_cast<float>(b.sum_x) / n;
    b.cy_px = static_cast<float>(b.sum_y) / n;
    // Central moments from integer sums: N sum_xx - sum_x^2 is exact in 64 bits here.
    const float n2 = n * n;
    const auto nn = std::uint64_t{b.n_high};
    b.mu20_px2 = static_cast<float>(nn * b.sum_xx - b.sum_x * b.sum_x) / n2;
    b.mu02_px2 = static_cast<float>(nn * b.sum_yy - b.sum_y * b.sum_y) / n2;
    b.mu11_px2 = static_cast<float>(static_cast<std::int64_t>(nn * b.sum_xy) -
                                    static_cast<std::int64_t>(b.sum_x * b.sum_y)) /
                 n2;
    b.orientation_rad = 0.5f * std::atan2(2.0f * b.mu11_px2, b.mu20_px2 - b.mu02_px2);
  }
  return Status::kOk;
}

}  // namespace

bool lambda_accepts(const ColorConfig& cfg, std::uint32_t n_high, float lambda) {
  const LambdaRow* row = nullptr;
  for (std::size_t r = 0; r < cfg.lambda_rows; ++r) {
    if (cfg.lambda_table[r].n_high <= n_high) row = &cfg.lambda_table[r];
  }
  if (row == nullptr) return false;
  return lambda >= row->least_lambda;
}

Status seed_fill(const ColorTable& table, const ColorConfig& cfg, const ImageView& image,
                 SeedFillWork& work, BlobList& out) {
  const Status valid = validate(image);
  if (!ok(valid)) return report_error(valid, "vision::seed_fill image");
  Scanner scanner(cfg, work, image.width_px);
  for (int y = 0; y < image.height_px; ++y) {
    classify_row(table, image, y, work.row_masks.data());
    if (!scanner.row(work.row_masks.data(), y)) {
      return report_error(Status::kCapacityExceeded, "vision::seed_fill runs");
    }
  }
  const Status status = collect(cfg, work.runs.data(), scanner.run_count(), out);
  if (!ok(status)) return report_error(status, "vision::seed_fill blobs");
  return status;
}

Status seed_fill_masks(const ColorConfig& cfg, const std::uint32_t* masks, int width_px,
                       int height_px, int stride, SeedFillWork& work, BlobList& out) {
  if (masks == nullptr || width_px <= 0 || height_px <= 0 || stride < width_px) {
    return report_error(Status::kInvalidArgument, "vision::seed_fill_masks");
  }
  if (width_px > 0xFFFE || height_px > 0xFFFF) {
    return report_error(Status::kCapacityExceeded, "vision::seed_fill_masks size");
  }
  Scanner scanner(cfg, work, width_px);
  for (int y = 0; y < height_px; ++y) {
    if (!scanner.row(masks + static_cast<long>(y) * stride, y)) {
      return report_error(Status::kCapacityExceeded, "vision::seed_fill runs");
    }
  }
  const Status status = collect(cfg, work.runs.data(), scanner.run_count(), out);
  if (!ok(status)) return report_error(status, "vision::seed_fill blobs");
  return status;
}

std::uint32_t first_run_from_row(const SeedFillWork& work, const BlobList& blobs, int y) {
  std::uint32_t lo = 0, hi = blobs.runs;
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (int{work.runs[mid].y} < y) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void paint_color_mask(const SeedFillWork& work, const BlobList& blobs, std::uint8_t color, int x0,
                      int y0, int x1, int y1, std::uint8_t* mask, int stride_bytes) {
  const auto width = static_cast<std::size_t>(x1 - x0 + 1);
  for (int y = y0; y <= y1; ++y) {
    std::memset(mask + static_cast<long>(y) * stride_bytes + x0, 0, width);
  }
  for (std::uint32_t k = first_run_from_row(work, blobs, y0);
       k < blobs.runs && int{work.runs[k].y} <= y1; ++k) {
    const Run& r = work.runs[k];
    if (r.color != color || int{r.x1} < x0 || int{r.x0} > x1) continue;
    const int from = r.x0 > x0 ? int{r.x0} : x0, to = r.x1 < x1 ? int{r.x1} : x1;
    std::memset(mask + static_cast<long>(r.y) * stride_bytes + from, 1,
                static_cast<std::size_t>(to - from + 1));
  }
}

}  // namespace stride::vision
