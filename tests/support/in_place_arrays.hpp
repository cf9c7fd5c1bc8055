#pragma once
// The check that a restore writes into the arrays a test already has (a view of them, the Python
// module's numpy arrays, stays valid; docs/python.md): each array keeps its address and holds the
// saved values bit for bit.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <vector>

namespace polycrack::testing {

// An array of a test's state: its name, where its bytes lie and how many.
struct StateArray {
  const char* name;
  const void* data;
  std::size_t bytes;
};

// `before` and `after` the same arrays of the test before and after the restore, `expected` those
// of a copy of the state saved.
inline void expectRestoredInPlace(const std::vector<StateArray>& before, const std::vector<StateArray>& after,
                                  const std::vector<StateArray>& expected) {
  ASSERT_EQ(after.size(), before.size());
  ASSERT_EQ(after.size(), expected.size());
  for (std::size_t a = 0; a < after.size(); ++a) {
    SCOPED_TRACE(after[a].name);
    EXPECT_EQ(after[a].data, before[a].data) << "the array was replaced: a view of it dangles";
    ASSERT_EQ(after[a].bytes, expected[a].bytes);
    EXPECT_EQ(std::memcmp(after[a].data, expected[a].data, after[a].bytes), 0) << "not the saved values";
  }
}

}  // namespace polycrack::testing
