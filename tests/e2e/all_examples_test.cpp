// End-to-end: every netlist under examples/ (found when the test binary starts,
// so a new example is covered without editing this file) is a working model.
// For each one, as a new user would run it:
//   - the file opens with a comment block saying what it shows (STYLE.md lesson 7);
//   - `causeway check FILE` exits 0;
//   - `causeway simulate FILE -q -o OUT.csv` exits 0 and writes a result with a
//     `time` first column and at least two rows (NETLIST.md section 4).
// An example that shows a failing run on purpose says so in its header with the
// line `# expect-exit: 3` (the convention of tests/corpus/): then simulate must
// exit with that status and, as NETLIST.md section 3 promises for status 3,
// still write the rows up to the failure.
// The physics of each example is checked by its own test (electrical_examples_test,
// pendulum_test, ...); this test only guarantees that none is broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/e2e/cli_runner.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::e2e {
namespace {

namespace fs = std::filesystem;

// Paths relative to the source tree, e.g. "examples/electrical/rc_step.yaml",
// sorted so the test order does not depend on the file system.
std::vector<std::string> example_netlists() {
  const fs::path root = fs::path(CAUSEWAY_SOURCE_DIR);
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / "examples"))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      found.push_back(fs::relative(entry.path(), root).generic_string());
  std::sort(found.begin(), found.end());
  return found;
}

// GoogleTest names allow only letters, digits and '_':
// "examples/electrical/rc_step.yaml" → "electrical_rc_step".
std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(std::string("examples/").size());
  name = name.substr(0, name.size() - std::string(".yaml").size());
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// The N of a `# expect-exit: N` line in the file's opening comment block; 0 without one.
int expected_exit_status(const std::string& relative) {
  std::ifstream in(source_path(relative));
  const std::string key = "expect-exit:";
  for (std::string line; std::getline(in, line) && line.rfind("#", 0) == 0;)
    if (auto at = line.find(key); at != std::string::npos)
      return std::stoi(line.substr(at + key.size()));
  return 0;
}

class EveryExample : public testing::TestWithParam<std::string> {};

TEST_P(EveryExample, StartsWithACommentBlock) {
  std::ifstream in(source_path(GetParam()));
  std::string first_line;
  ASSERT_TRUE(std::getline(in, first_line)) << GetParam() << " is empty";
  EXPECT_TRUE(first_line.rfind("#", 0) == 0)
      << GetParam()
      << " should open with a comment saying what it shows; first line: " << first_line;
}

TEST_P(EveryExample, Checks) {
  CliResult cli = run_causeway({"check", source_path(GetParam())}, fresh_temp_dir());
  EXPECT_EQ(cli.exit_status, 0) << "causeway check " << GetParam() << "\n" << cli.err;
  EXPECT_NE(cli.out.find("structurally sound"), std::string::npos) << cli.out;
}

TEST_P(EveryExample, SimulatesToACsvWithTimeAndRows) {
  const fs::path dir = fresh_temp_dir();
  const fs::path result = dir / "result.csv";
  CliResult cli =
      run_causeway({"simulate", source_path(GetParam()), "-q", "-o", result.string()}, dir);
  const int expected = expected_exit_status(GetParam());
  ASSERT_EQ(cli.exit_status, expected) << "causeway simulate " << GetParam() << "\n" << cli.err;
  ASSERT_TRUE(fs::exists(result)) << "no result file for " << GetParam();
  CsvTable table = CsvTable::read(result);
  ASSERT_FALSE(table.names().empty()) << "empty header in the result of " << GetParam();
  EXPECT_EQ(table.names().front(), "time");
  EXPECT_GE(table.row_count(), 2u) << "the result of " << GetParam() << " has too few rows";
  EXPECT_GE(table.names().size(), 2u) << "the result of " << GetParam() << " has no outputs";
}

INSTANTIATE_TEST_SUITE_P(Examples, EveryExample, testing::ValuesIn(example_netlists()), test_name);

}  // namespace
}  // namespace causeway::e2e
