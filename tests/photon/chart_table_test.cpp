// ChartTable, the photon lookup's per-gather-point views by chart: a chart
// added is found until the next clear() and not after it, growth past load
// 1/2 keeps every entry, and the size follows the charts touched, not their
// ids.
#include "photon/chart_table.hpp"

#include <gtest/gtest.h>

#include <unordered_map>

#include "engine/rng.hpp"

namespace gspm {
namespace {

// The lookup's use: find, else add and fill.
uint64_t findOrAdd(ChartTable<uint64_t>& table, uint32_t chart, uint64_t value, int& added) {
  if (const uint64_t* v = table.find(chart)) return *v;
  ++added;
  return table.add(chart) = value;
}

TEST(ChartTable, FindsWhatWasAddedUntilTheNextClear) {
  ChartTable<uint64_t> table;
  int added = 0;
  table.clear();
  EXPECT_EQ(table.find(7), nullptr);
  EXPECT_EQ(findOrAdd(table, 7, 22, added), 22u);
  EXPECT_EQ(findOrAdd(table, 7, 99, added), 22u);
  EXPECT_EQ(findOrAdd(table, 0, 1, added), 1u);
  EXPECT_EQ(added, 2);
  EXPECT_EQ(table.size(), 2u);
  table.clear();  // a new gather point: nothing found from the last one
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.find(7), nullptr);
  EXPECT_EQ(table.find(0), nullptr);
  EXPECT_EQ(findOrAdd(table, 7, 23, added), 23u);
  EXPECT_EQ(added, 3);
}

TEST(ChartTable, GrowsKeepingEveryEntryAndForgetsThemAll) {
  ChartTable<uint64_t> table;
  Rng rng(5, RngDomain::Test, 0);
  std::unordered_map<uint32_t, uint64_t> previous;
  for (int point = 0; point < 4; ++point) {
    table.clear();
    for (const auto& [chart, v] : previous) ASSERT_EQ(table.find(chart), nullptr) << chart;
    std::unordered_map<uint32_t, uint64_t> expected;
    // Ids at random over uint32, and in runs and with a power-of-two stride
    // (a mesh's neighbours, a grid's rows): thousands of charts, so the
    // table doubles several times within one point.
    int added = 0;
    for (int k = 0; k < 3000; ++k) {
      const uint32_t chart = k % 3 == 0   ? uint32_t(rng.uniform() * 4.0e9f)
                             : k % 3 == 1 ? uint32_t(1000 * point + k)
                                          : uint32_t(4096 * k);
      const uint64_t v = (uint64_t(point) << 32) | chart;
      expected.emplace(chart, v);
      ASSERT_EQ(findOrAdd(table, chart, v, added), v);
    }
    EXPECT_EQ(table.size(), expected.size());
    EXPECT_EQ(size_t(added), expected.size());
    for (const auto& [chart, v] : expected) {
      const uint64_t* found = table.find(chart);
      ASSERT_NE(found, nullptr) << chart;
      ASSERT_EQ(*found, v) << chart;
    }
    // Power of two, load at most 1/2 and more than 1/4.
    const size_t capacity = table.capacity();
    EXPECT_EQ(capacity & (capacity - 1), 0u);
    EXPECT_LE(2 * table.size(), capacity);
    EXPECT_GT(4 * table.size(), capacity);
    previous = std::move(expected);
  }
}

TEST(ChartTable, SizedByChartsTouchedNotByTheirIds) {
  ChartTable<uint64_t> table;
  int added = 0;
  table.clear();
  for (uint32_t chart : {0u, 999'999u, 4'000'000'000u, 123'456'789u})
    findOrAdd(table, chart, 1, added);
  EXPECT_EQ(table.capacity(), ChartTable<uint64_t>::kMinCapacity);
  EXPECT_LT(table.bytes(), 2048u);
}

}  // namespace
}  // namespace gspm
