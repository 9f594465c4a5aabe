#pragma once
// Open-addressing hash containers for 64-bit keys, used in the low-level search's hot loops.

#include <cstdint>
#include <vector>

namespace mrmp::detail {

/// Hash map from uint64 keys (any value but kEmptyKey) to uint32 values, linear probing.
/// clear() costs O(number of inserted keys), so one map can serve many small searches.
class FlatMap64 {
 public:
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

  FlatMap64() { rehash(64); }

  /// Value of `key`, or nullptr.
  std::uint32_t* find(std::uint64_t key) noexcept {
    std::size_t i = slot(key);
    while (true) {
      if (keys_[i] == key) return &values_[i];
      if (keys_[i] == kEmptyKey) return nullptr;
      i = (i + 1) & mask_;
    }
  }
  /// Const lookup.
  const std::uint32_t* find(std::uint64_t key) const noexcept {
    return const_cast<FlatMap64*>(this)->find(key);
  }
  /// Inserts (key, value) if absent; returns the stored value's address and whether it was new.
  std::pair<std::uint32_t*, bool> insert(std::uint64_t key, std::uint32_t value) {
    if ((used_.size() + 1) * 2 > keys_.size()) rehash(keys_.size() * 2);
    std::size_t i = slot(key);
    while (true) {
      if (keys_[i] == key) return {&values_[i], false};
      if (keys_[i] == kEmptyKey) {
        keys_[i] = key;
        values_[i] = value;
        used_.push_back(static_cast<std::uint32_t>(i));
        return {&values_[i], true};
      }
      i = (i + 1) & mask_;
    }
  }
  /// Whether `key` is present.
  bool contains(std::uint64_t key) const noexcept { return find(key) != nullptr; }
  /// Number of keys.
  std::size_t size() const noexcept { return used_.size(); }
  /// Whether there are no keys.
  bool empty() const noexcept { return used_.empty(); }
  /// Removes every key.
  void clear() noexcept {
    if (used_.size() * 8 < keys_.size()) {
      for (auto i : used_) keys_[i] = kEmptyKey;
    } else {
      std::fill(keys_.begin(), keys_.end(), kEmptyKey);
    }
    used_.clear();
  }
  /// Calls f(key, value) for every entry.
  template <class F>
  void forEach(F&& f) const {
    for (auto i : used_) f(keys_[i], values_[i]);
  }

 private:
  std::size_t slot(std::uint64_t key) const noexcept {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    std::vector<std::uint32_t> old_values = std::move(values_);
    keys_.assign(capacity, kEmptyKey);
    values_.assign(capacity, 0);
    mask_ = capacity - 1;
    used_.clear();
    for (std::size_t i = 0; i < old_keys.size(); ++i) {
      if (old_keys[i] == kEmptyKey) continue;
      std::size_t j = slot(old_keys[i]);
      while (keys_[j] != kEmptyKey) j = (j + 1) & mask_;
      keys_[j] = old_keys[i];
      values_[j] = old_values[i];
      used_.push_back(static_cast<std::uint32_t>(j));
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::vector<std::uint32_t> used_;
  std::size_t mask_ = 0;
};

}  // namespace mrmp::detail
