// The tree search's dominance table (docs/algorithms.md, "Tree search
// (bnb)": why it is sound together with the canonical rule).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace spaplan::bnb::detail {

inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Bounded table of non-dominated partial schedules: for a key (the discrete
// state) a few frontier vectors; a state whose frontier is componentwise >=
// a stored one of the same key is dominated. Fixed ways per bucket, a
// deterministic replacement, growth by doubling up to a byte cap.
class DominanceTable {
 public:
  DominanceTable(int key_words, int dims, std::size_t max_bytes) : kw_(key_words), fd_(dims), max_bytes_(max_bytes) {
    resize(std::size_t{1} << 10);
  }
  std::size_t bytes() const { return keys_.size() * 8 + vals_.size() * 8 + used_.size() + next_.size(); }
  bool can_grow() const { return bytes() * 2 <= max_bytes_; }
  bool wants_growth() const { return count_ * 10 > buckets_ * kWays * 7; }
  void grow() {
    std::vector<std::uint64_t> k = std::move(keys_);
    std::vector<double> v = std::move(vals_);
    std::vector<std::uint8_t> u = std::move(used_);
    std::size_t old = buckets_;
    resize(old * 2);
    for (std::size_t s = 0; s < old * kWays; ++s)
      if (u[s]) insert(&k[s * kw_], &v[s * fd_], hash(&k[s * kw_]));
  }
  std::uint64_t hash(const std::uint64_t* key) const {
    std::uint64_t h = 0x12345678ULL;
    for (int i = 0; i < kw_; ++i) h = mix(h ^ key[i]);
    return h;
  }
  // True when a stored entry dominates (key, vals); otherwise stores it.
  bool check_insert(const std::uint64_t* key, const double* vals) {
    std::uint64_t h = hash(key);
    std::size_t b = h & (buckets_ - 1);
    for (int w = 0; w < kWays; ++w) {
      std::size_t s = b * kWays + w;
      if (used_[s] && same_key(s, key) && leq(&vals_[s * fd_], vals)) return true;
    }
    insert(key, vals, h);
    return false;
  }

 private:
  static constexpr int kWays = 4;
  void resize(std::size_t buckets) {
    buckets_ = buckets;
    keys_.assign(buckets * kWays * kw_, 0);
    vals_.assign(buckets * kWays * fd_, 0.0);
    used_.assign(buckets * kWays, 0);
    next_.assign(buckets, 0);
    count_ = 0;
  }
  bool same_key(std::size_t s, const std::uint64_t* key) const {
    return std::equal(key, key + kw_, keys_.begin() + static_cast<std::ptrdiff_t>(s * kw_));
  }
  bool leq(const double* a, const double* b) const {
    for (int i = 0; i < fd_; ++i)
      if (!(a[i] <= b[i])) return false;
    return true;
  }
  void insert(const std::uint64_t* key, const double* vals, std::uint64_t h) {
    std::size_t b = h & (buckets_ - 1);
    int slot = -1;
    for (int w = 0; w < kWays && slot < 0; ++w) {  // replace an entry the new one dominates
      std::size_t s = b * kWays + w;
      if (used_[s] && same_key(s, key) && leq(vals, &vals_[s * fd_])) slot = w;
    }
    for (int w = 0; w < kWays && slot < 0; ++w)
      if (!used_[b * kWays + w]) slot = w;
    if (slot < 0) {
      slot = next_[b];
      next_[b] = static_cast<std::uint8_t>((next_[b] + 1) % kWays);
    }
    std::size_t s = b * kWays + static_cast<std::size_t>(slot);
    if (!used_[s]) ++count_;
    used_[s] = 1;
    std::copy(key, key + kw_, keys_.begin() + static_cast<std::ptrdiff_t>(s * kw_));
    std::copy(vals, vals + fd_, vals_.begin() + static_cast<std::ptrdiff_t>(s * fd_));
  }

  int kw_, fd_;
  std::size_t max_bytes_;
  std::size_t buckets_ = 0, count_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<double> vals_;
  std::vector<std::uint8_t> used_, next_;
};

}  // namespace spaplan::bnb::detail
