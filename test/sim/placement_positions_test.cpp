#include "imutk/sim/placement_positions.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"

namespace imutk::sim {
namespace {

std::string refusal(const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "imutk_positions_test.json";
  write_file_atomically(path, text);
  try {
    (void)load_positions(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlacementPositions, TheThesisPositionsReadAndUnknownKeysAreRefusedWithTheirPath) {
  const PlacementPositions thesis = load_positions("data/thesis/positions.json");
  ASSERT_FALSE(thesis.placements.empty());
  EXPECT_NE(thesis.find(thesis.placements.front().placement), nullptr);
  EXPECT_EQ(refusal(R"({"placements": {"A": {"position_m": [0, 0.1, 0.2]}}})"), "");
  EXPECT_NE(refusal(R"({"placements": {"A": {"position_m": [0, 0.1, 0.2], "sorce": "x"}}})")
                .find("unknown key 'placements.A.sorce' (accepted here: position_m, source)"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"frame": "body", "placement": {}})").find("unknown key 'placement'"), std::string::npos);
  EXPECT_NE(refusal(R"({"placements": {"A": {"position_m": [0, 0.1]}}})").find("'placements.A.position_m'"),
            std::string::npos);
}

}  // namespace
}  // namespace imutk::sim
