// The controllers a user can choose (sim/controller_choice.hpp): one list for every command.
#include <gtest/gtest.h>

#include "imutk/sim/controller_choice.hpp"

namespace imutk::sim {
namespace {

TEST(ControllerChoice, NamesAreTheKindsInOrderAndParseBack) {
  const std::vector<std::string> names = controller_names();
  ASSERT_EQ(names.size(), controller_kinds.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(controller_kind(names[i]), controller_kinds[i]);
  EXPECT_EQ(controller_names_text(), "thesis | pid | lqr");
}

}  // namespace
}  // namespace imutk::sim
