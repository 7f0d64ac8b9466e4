// The report folder is replaced as one set (writer.hpp): an injected failure and a SIGKILL mid-write.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "imutk/core/atomic_file.hpp"
#include "imutk/core/error.hpp"
#include "imutk/report/document.hpp"
#include "imutk/report/html.hpp"
#include "imutk/report/markdown.hpp"
#include "imutk/report/writer.hpp"
#include "shared_data.hpp"

namespace imutk::report {
namespace {

Document small_document() {
  Document d;
  Table table;
  table.header = {"group", "published"};
  table.rows = {{{"A", false, ""}, {"44.44", true, "data give 44.57"}}};
  d.sections.push_back({"table", "Table", {Paragraph{"a & b"}, table}});
  return d;
}

// Issue 21: a report folder is never a mix. The second study's write fails after its results.json is built (a
// progress callback that throws stands for a full disk), or the process is killed there: the folder still holds the
// first study's whole set, and what is not the report's (here notes.txt) stays.
Document study(const std::string& name) {
  Document d = small_document();
  d.title = name;
  d.results["study"] = name;
  return d;
}

void expect_first_study(const std::filesystem::path& folder) {
  EXPECT_EQ(nlohmann::json::parse(read_file(folder / "results.json")).at("study"), "first");
  EXPECT_NE(read_file(folder / "report.html").find("<h1>first</h1>"), std::string::npos);
  EXPECT_NE(read_file(folder / "report.md").find("# first\n"), std::string::npos);
  EXPECT_EQ(read_file(folder / "notes.txt"), "mine");
}

std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Writer, AFailureMidWriteLeavesTheOldSetWhole) {
  test::TempDir dir;
  const auto folder = dir / "out";
  write_report(study("first"), folder);
  write_file_atomically(folder / "notes.txt", "mine");
  const auto fail_at_html = [](double, std::string_view stage) {
    if (stage == "html") throw IoError("No space left on device (injected)");
  };
  EXPECT_THROW(write_report(study("second"), folder, {}, fail_at_html), IoError);
  expect_first_study(folder);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out"}) << "the staging folder is removed";

  write_report(study("second"), folder, parse_formats("json"));
  EXPECT_EQ(nlohmann::json::parse(read_file(folder / "results.json")).at("study"), "second");
  EXPECT_EQ(entries(folder), (std::vector<std::string>{"notes.txt", "results.json"}))
      << "the old report.html and report.md belong to the old set";
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out"});
}

TEST(WriterDeathTest, ASigkillMidWriteLeavesTheOldSetWholeAndTheNextRunCleansUp) {
  test::TempDir dir;
  const auto folder = dir / "out";
  write_report(study("first"), folder);
  write_file_atomically(folder / "notes.txt", "mine");
  const auto kill_at_html = [](double, std::string_view stage) {
    if (stage == "html") ::kill(::getpid(), SIGKILL);
  };
  EXPECT_EXIT(write_report(study("second"), folder, {}, kill_at_html), testing::KilledBySignal(SIGKILL), "");
  expect_first_study(folder);
  const auto left = entries(dir.path());
  ASSERT_EQ(left.size(), 2u) << "the killed run's staging folder stays until the next run";
  EXPECT_TRUE(left[1].starts_with("out.tmp.")) << left[1];
  EXPECT_TRUE(std::filesystem::exists(dir / left[1] / "results.json"));
  remove_stale_temporaries(dir.path());  // what every command does at start-up beside its outputs
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out"});
  expect_first_study(folder);
}

}  // namespace
}  // namespace imutk::report
