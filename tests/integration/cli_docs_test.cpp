// The project documents itself: docs/architecture.md's parameter section is what the parameter
// table says (as `crashsweep parameters --markdown` prints it), and nothing points outside the
// repository.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "build_paths.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace crashsweep {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CliDocs, TheArchitecturesParameterSectionIsTheParameterTable) {
  const testing::TempDir dir;
  const auto run =
      testing::run_process({CRASHSWEEP_BINARY, "parameters", "--markdown"}, dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string doc = read(fs::path(CRASHSWEEP_SOURCE_DIR) / "docs" / "architecture.md");
  const std::string begin = "<!-- parameters: made by `crashsweep parameters --markdown` -->\n";
  const std::string end = "\n<!-- end of parameters -->";
  const auto from = doc.find(begin);
  const auto to = doc.find(end);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  std::string printed = run.out;
  while (!printed.empty() && printed.back() == '\n') printed.pop_back();
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), printed)
      << "docs/architecture.md is stale: paste `crashsweep parameters --markdown` into it";
  // and a scenario the table does not have is refused
  EXPECT_EQ(
      testing::run_process({CRASHSWEEP_BINARY, "parameters", "rollover"}, dir.path()).exit_code, 2);
}

TEST(CliDocs, TheBashCompletionOffersSubcommandsAndOptionsOfWhatIsTyped) {
  const testing::TempDir dir;
  const auto script = testing::run_process({CRASHSWEEP_BINARY, "completion", "bash"}, dir.path());
  ASSERT_EQ(script.exit_code, 0) << script.err;
  const auto file = dir.write("crashsweep.bash", script.out);
  // bash completes as it would at a prompt: the words typed, the word under the cursor
  const auto complete = [&](const std::string& words) {
    const std::string line = "source " + file.string() + "; COMP_WORDS=(" + words +
                             "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _crashsweep; "
                             "echo \"${COMPREPLY[@]}\"";
    return testing::run_process({"/bin/bash", "-c", line}, dir.path()).out;
  };
  EXPECT_EQ(complete("crashsweep ru"), "run\n");
  EXPECT_EQ(complete("crashsweep store ch"), "check\n");
  EXPECT_EQ(complete("crashsweep submit --secret"), "--secret-file\n");
  // an option of another subcommand is not offered
  EXPECT_EQ(complete("crashsweep query --secret"), "\n");
  EXPECT_EQ(testing::run_process({CRASHSWEEP_BINARY, "completion", "zsh"}, dir.path()).exit_code,
            2);
}

TEST(CliDocs, NothingPointsOutsideTheRepository) {
  const fs::path root(CRASHSWEEP_SOURCE_DIR);
  std::size_t read_files = 0;
  for (const char* top :
       {"common", "services", "idl", "jobs", "deploy", "docs", "cmake", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      if (!entry.is_regular_file() || entry.path().filename() == "cli_docs_test.cpp") continue;
      const std::string text = read(entry.path());
      ++read_files;
      EXPECT_EQ(text.find("DESIGN 3"), std::string::npos) << entry.path();
      EXPECT_EQ(text.find("shared/DESIGN"), std::string::npos) << entry.path();
    }
  }
  const std::string readme = read(root / "README.md");
  EXPECT_EQ(readme.find("DESIGN"), std::string::npos);
  EXPECT_GT(read_files, 100U);
}

}  // namespace
}  // namespace crashsweep
