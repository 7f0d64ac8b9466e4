#include "column_memory.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <memory>
#include <numeric>
#include <vector>

namespace imutk::io::detail {
namespace {

// Population backs pages without touching what they hold, over any range (unaligned, empty, reversed).
TEST(ColumnMemory, PopulateKeepsContents) {
  const std::size_t n = 3 << 20;
  std::unique_ptr<char[]> bytes(new char[n]);
  for (std::size_t i = 0; i < n; i += 4093) bytes[i] = static_cast<char>(i % 127);
  populate(bytes.get() + 17, bytes.get() + n - 5);
  populate(bytes.get() + 100, bytes.get() + 100);
  populate(bytes.get() + 200, bytes.get() + 100);
  for (std::size_t i = 0; i < n; i += 4093) ASSERT_EQ(bytes[i], static_cast<char>(i % 127)) << i;
}

// A reservation large enough for huge pages (and a small one) keeps the values already in the column, and the
// appends that outgrow it keep every value in order.
TEST(ColumnMemory, ReservationsAndGrowthKeepTheValuesInOrder) {
  for (const std::size_t reserved : {std::size_t{100}, std::size_t{3} << 20}) {
    std::vector<double> column{1.5, -2.5};
    reserve_column(column, reserved);
    EXPECT_GE(column.capacity(), reserved);
    ASSERT_EQ(column, (std::vector<double>{1.5, -2.5}));
    std::vector<double> rows(reserved / 3 + 7);
    std::iota(rows.begin(), rows.end(), 0.0);
    for (int append = 0; append < 5; ++append) append_to_column(column, rows);
    ASSERT_EQ(column.size(), 2 + 5 * rows.size());
    EXPECT_GT(column.capacity(), reserved);  // grown past the reservation
    for (std::size_t i = 2; i < column.size(); i += 997)
      ASSERT_EQ(column[i], static_cast<double>((i - 2) % rows.size())) << i;
    EXPECT_EQ(column.back(), static_cast<double>(rows.size() - 1));
  }
}

}  // namespace
}  // namespace imutk::io::detail
