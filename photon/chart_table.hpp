// One gather point's per-chart values (the photon lookup's chart views,
// photon_gather_radiance.cpp), found by chart id: an open-addressing hash
// table (linear probing, power-of-two capacity, doubled when the load would
// pass 1/2) whose slots hold the values themselves. Its size follows what
// one gather point touches (at most the set's sample count of charts), not
// the scene's triangle count. clear() empties only the slots the last point
// wrote (the touched list), so nothing scales with the capacity per point.
//
// The values sit in the slots rather than in a dense array behind an index:
// a found value's address is then a function of the hash alone, as it was
// with the per-triangle array this replaces, and the lookup's reads of it
// start before the key comparison resolves (a predicted branch). An index
// load in between measurably slowed the lookup in the Cornell box.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace gspm {

template <typename Value>
class ChartTable {
 public:
  static constexpr size_t kMinCapacity = 64;  // slots: the Cornell box touches ~13 charts a point
  static constexpr uint32_t kEmpty = ~0u;     // a slot's key when it holds no chart

  ChartTable() { resize(kMinCapacity); }

  // Starts a gather point: forgets every entry (O(entries)).
  void clear() {
    for (uint32_t k = 0; k < used_; ++k) keys_[touched_[k]] = kEmpty;
    used_ = 0;
  }

  // The value of `chart` since the last clear(), or nullptr if it has none
  // yet (add() it then).
  Value* find(uint32_t chart) {
    for (size_t i = home(chart);; i = (i + 1) & mask_) {
      const uint32_t k = keys_[i];
      if (k == chart) [[likely]]
        return &values_[i];
      if (k == kEmpty) return nullptr;
    }
  }
  // A value for `chart` (any id but kEmpty), which find() did not find, for
  // the caller to fill; it holds until the next add() or clear().
  Value& add(uint32_t chart) {
    assert(chart != kEmpty);
    if (2 * (used_ + 1) > capacity_) [[unlikely]]
      resize(2 * capacity_);
    return values_[place(chart)];
  }

  size_t size() const { return used_; }          // charts since the last clear()
  size_t capacity() const { return capacity_; }  // slots
  size_t bytes() const {
    return keys_.capacity() * sizeof(uint32_t) + values_.capacity() * sizeof(Value) +
           touched_.capacity() * sizeof(uint32_t);
  }

 private:
  // Fibonacci hashing: the top bits of chart * 2^32 / phi, so that charts
  // with nearby or strided ids spread over the table.
  size_t home(uint32_t chart) const { return (chart * 0x9E3779B9u) >> shift_; }

  // Claims the first empty slot from chart's home (chart known absent).
  size_t place(uint32_t chart) {
    size_t i = home(chart);
    while (keys_[i] != kEmpty) i = (i + 1) & mask_;
    keys_[i] = chart;
    touched_[used_++] = uint32_t(i);
    return i;
  }

  // Re-slots this gather point's entries into `capacity` slots (a power of two).
  [[gnu::noinline]] void resize(size_t capacity) {
    std::vector<uint32_t> keys(capacity, kEmpty), touched(capacity / 2);
    std::vector<Value> values(capacity);
    keys.swap(keys_);
    values.swap(values_);
    touched.swap(touched_);
    capacity_ = capacity;
    mask_ = capacity - 1;
    shift_ = 32;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
    const uint32_t used = used_;
    used_ = 0;
    for (uint32_t k = 0; k < used; ++k)
      values_[place(keys[touched[k]])] = std::move(values[touched[k]]);
  }

  std::vector<uint32_t> keys_;     // chart in each slot, or kEmpty
  std::vector<Value> values_;      // values_[i] is keys_[i]'s
  std::vector<uint32_t> touched_;  // touched_[0, used_): slots written since the last clear()
  uint32_t used_ = 0;
  size_t capacity_ = 0;
  size_t mask_ = 0;
  int shift_ = 32;
};

}  // namespace gspm
