// The sentinel framing and the addressed-attributed envelope of LMCP on TCP,
// as UxAS (UxAS_SentinelSerialBuffer, AddressedAttributedMessage) and
// AMASE's lmcplib (LMCPFactory.packMessage) write them.
#include <fmt/format.h>

#include <charconv>

#include "spaplan/interop/lmcp_wire.hpp"

namespace spaplan::interop::lmcp {

namespace {

constexpr std::string_view kBeforeSize = "+=+=+=+=";
constexpr std::string_view kAfterSize = "#@#@#@#@";
constexpr std::string_view kBeforeChecksum = "!%!%!%!%";
constexpr std::string_view kAfterChecksum = "?^?^?^?^";
// A decimal size or checksum longer than this is garbage (uint32: 10 digits).
constexpr std::size_t kMaxDigits = 10;

std::uint32_t byte_sum(std::string_view s) {
  std::uint32_t sum = 0;
  for (unsigned char c : s) sum += c;
  return sum;
}

// "address$contentType|descriptor|group|entity|service$payload"; the
// payload may hold '$' and '|', so only the first two '$' split.
std::optional<std::string> split_addressed(std::string_view data, Frame& f) {
  const std::size_t a = data.find('$');
  if (a == std::string_view::npos) return "no '$' after the address";
  const std::size_t b = data.find('$', a + 1);
  if (b == std::string_view::npos) return "no '$' after the attributes";
  f.address = std::string(data.substr(0, a));
  const std::string_view attrs = data.substr(a + 1, b - a - 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t bar = attrs.find('|', start);
    parts.emplace_back(attrs.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  if (parts.size() != 5) {
    return fmt::format("the attributes \"{}\" have {} fields, expected 5 (contentType|descriptor|group|entity|service)",
                       std::string(attrs.substr(0, 80)), parts.size());
  }
  f.content_type = parts[0];
  f.descriptor = parts[1];
  f.source_group = parts[2];
  f.source_entity = parts[3];
  f.source_service = parts[4];
  if (f.address.empty()) return "an empty address";
  if (f.content_type.empty()) return "an empty content type";
  f.payload = std::string(data.substr(b + 1));
  return std::nullopt;
}

bool parse_decimal(std::string_view s, std::uint64_t& v) {
  if (s.empty() || s.size() > kMaxDigits) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

Frame lmcp_frame(std::string payload, const std::string& full_name) {
  Frame f;
  f.address = full_name;
  f.content_type = "lmcp";
  f.descriptor = full_name;
  f.payload = std::move(payload);
  return f;
}

std::string sentinel(const Frame& f) {
  const std::string data = fmt::format("{}${}|{}|{}|{}|{}${}", f.address, f.content_type, f.descriptor, f.source_group,
                                       f.source_entity, f.source_service, f.payload);
  return fmt::format("{}{}{}{}{}{}{}", kBeforeSize, data.size(), kAfterSize, data, kBeforeChecksum, byte_sum(data),
                     kAfterChecksum);
}

void FrameReader::feed(std::string_view bytes) { buf_.append(bytes); }

void FrameReader::reset() {
  base_ += buf_.size();
  buf_.clear();
  noise_ = 0;
  after_bad_ = false;
}

std::optional<Frame> FrameReader::next(std::string* error) {
  auto drop = [&](std::size_t n) {
    buf_.erase(0, n);
    base_ += n;
  };
  auto bad = [&](std::size_t skip, const std::string& what) -> std::optional<Frame> {
    if (error) *error = fmt::format("stream byte {}: bad frame: {}; skipped", base_, what);
    drop(skip);
    after_bad_ = true;
    noise_ = 0;
    return std::nullopt;
  };
  auto skip_noise = [&](std::size_t n) {
    if (noise_ == 0) noise_at_ = base_;
    // Whitespace between frames is not worth a message.
    if (std::string_view(buf_).substr(0, n).find_first_not_of(std::string_view(" \r\n\t\0", 5)) != std::string_view::npos)
      noise_ += n;
    drop(n);
  };
  // Skip to the next sentinel (keeping what may be the start of one).
  const std::size_t start = buf_.find(kBeforeSize);
  if (start == std::string::npos) {
    const std::size_t keep = std::min(buf_.size(), kBeforeSize.size() - 1);
    skip_noise(buf_.size() - keep);
    return std::nullopt;
  }
  if (start > 0) skip_noise(start);
  if (noise_ > 0) {
    const bool report = !after_bad_;
    const std::size_t at = noise_at_, n = noise_;
    noise_ = 0;
    if (report && error) {
      *error = fmt::format("stream byte {}: {} bytes outside any frame; skipped", at, n);
      return std::nullopt;
    }
  }
  // +=+=+=+= SIZE #@#@#@#@
  const std::size_t size_at = kBeforeSize.size();
  const std::size_t after_size = buf_.find(kAfterSize, size_at);
  if (after_size == std::string::npos) {
    if (buf_.size() - size_at > kMaxDigits + kAfterSize.size()) return bad(kBeforeSize.size(), "no size after \"+=+=+=+=\"");
    return std::nullopt;
  }
  std::uint64_t size = 0;
  if (!parse_decimal(std::string_view(buf_).substr(size_at, after_size - size_at), size)) {
    return bad(kBeforeSize.size(), fmt::format("the size \"{}\" is not a decimal number",
                                               buf_.substr(size_at, std::min<std::size_t>(after_size - size_at, 20))));
  }
  if (size > max_) return bad(kBeforeSize.size(), fmt::format("a frame of {} bytes, above the limit of {}", size, max_));
  const std::size_t data_at = after_size + kAfterSize.size();
  const std::size_t sum_marker = data_at + static_cast<std::size_t>(size);
  if (buf_.size() < sum_marker + kBeforeChecksum.size()) return std::nullopt;
  if (std::string_view(buf_).substr(sum_marker, kBeforeChecksum.size()) != kBeforeChecksum) {
    return bad(kBeforeSize.size(), fmt::format("no \"!%!%!%!%\" after the {} bytes the size gives", size));
  }
  const std::size_t sum_at = sum_marker + kBeforeChecksum.size();
  const std::size_t after_sum = buf_.find(kAfterChecksum, sum_at);
  if (after_sum == std::string::npos) {
    if (buf_.size() - sum_at > kMaxDigits + kAfterChecksum.size()) return bad(kBeforeSize.size(), "no \"?^?^?^?^\" after the checksum");
    return std::nullopt;
  }
  std::uint64_t sum = 0;
  if (!parse_decimal(std::string_view(buf_).substr(sum_at, after_sum - sum_at), sum)) {
    return bad(kBeforeSize.size(), "the checksum is not a decimal number");
  }
  const std::string_view data = std::string_view(buf_).substr(data_at, static_cast<std::size_t>(size));
  const std::uint32_t computed = byte_sum(data);
  if (sum != computed) return bad(after_sum + kAfterChecksum.size(), fmt::format("checksum {}, but the bytes sum to {}", sum, computed));
  Frame f;
  f.offset = base_;
  if (auto why = split_addressed(data, f)) return bad(after_sum + kAfterChecksum.size(), *why);
  drop(after_sum + kAfterChecksum.size());
  after_bad_ = false;
  return f;
}

}  // namespace spaplan::interop::lmcp
