// Issue 8, "Bad input, told plainly": every malformed input of the table gives exactly its
// message, and docs/bad-input.md is the table as printed. `--markdown` prints the document.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <map>

#include "tests/core/bad_input/bad_input_cases.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

TEST(BadInput, EveryCaseGivesItsMessage) {
  for (const BadInputCase& c : bad_input_cases()) {
    if (!c.reader->available()) continue;  // e.g. built without ROS bag support
    EXPECT_EQ(run_bad_input_case(c), c.expected) << c.reader->name << ": " << c.malformation;
  }
}

TEST(BadInput, EveryReaderHasAtLeastTenCases) {
  std::map<std::string, int> counts;
  for (const BadInputCase& c : bad_input_cases()) ++counts[c.reader->name];
  for (const auto& [reader, count] : counts) EXPECT_GE(count, 10) << reader;
}

TEST(BadInput, EveryMessageNamesAFile) {
  for (const BadInputCase& c : bad_input_cases()) {
    EXPECT_NE(c.expected.find("<tmp>"), std::string::npos) << c.reader->name << ": " << c.malformation;
  }
}

TEST(BadInput, DocsAreTheGeneratedTable) {
  const std::string docs = read_text(source_dir() / "docs" / "bad-input.md");
  EXPECT_TRUE(docs == bad_input_markdown())
      << "docs/bad-input.md is not the table the cases print; regenerate it with\n"
      << "  build/tests/test_core_bad_input --markdown > docs/bad-input.md";
}

}  // namespace
}  // namespace floorcue::test

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0) {
      std::cout << floorcue::test::bad_input_markdown();
      return 0;
    }
    if (std::strcmp(argv[i], "--actual") == 0) {  // what every case gives now, one per line
      for (const auto& c : floorcue::test::bad_input_cases()) {
        std::cout << floorcue::test::run_bad_input_case(c) << std::endl;
      }
      return 0;
    }
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
