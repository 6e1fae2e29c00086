// The shell completion scripts (brink --generate bash|zsh) against the help texts: every option each
// subcommand's --help lists is completed, both scripts parse (bash -n, zsh -n), and bash really
// completes a prefix to the option and --method to the registry's names.
#include <gtest/gtest.h>

#include <sstream>

#include "brink/method.hpp"
#include "cli/cli_support.hpp"

namespace brink {
namespace {

// The option names of a --help text: the first words of its lines "  -o,--output TEXT ...".
std::vector<std::string> help_options(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("  -")) continue;
    const std::string first = line.substr(2, line.find(' ', 2) - 2);
    std::istringstream parts(first);
    for (std::string name; std::getline(parts, name, ',');) names.push_back(name);
  }
  return names;
}

TEST(ShellCompletion, EveryOptionOfEveryHelpIsCompleted) {
  test::Scratch dir;
  const auto bash = dir.brink("--generate bash");
  const auto zsh = dir.brink("--generate zsh");
  ASSERT_EQ(bash.code, 0) << bash.err;
  ASSERT_EQ(zsh.code, 0) << zsh.err;
  for (const char* command : {"detect", "eval", "compare", "reconstruct"}) {
    const auto help = dir.brink(std::string(command) + " --help");
    const std::vector<std::string> names = help_options(help.out);
    ASSERT_GT(names.size(), 10u) << command;
    // bash: the command's line of the case statement names every option.
    const std::size_t at = bash.out.find(std::string("    ") + command + ") options=\"");
    ASSERT_NE(at, std::string::npos) << command;
    const std::size_t open = bash.out.find('"', at) + 1;
    std::string line = " ";  // appended: GCC 12's -Wrestrict misreads " " + std::string
    line += bash.out.substr(open, bash.out.find('"', open) - open);
    line += " ";
    // zsh: the command's block of _arguments specs.
    const std::size_t block = zsh.out.find(std::string("    ") + command + ")\n");
    ASSERT_NE(block, std::string::npos) << command;
    const std::string specs = zsh.out.substr(block, zsh.out.find(";;", block) - block);
    for (const std::string& name : names) {
      EXPECT_NE(line.find(" " + name + " "), std::string::npos) << command << " " << name << " (bash)";
      if (name != "-h" && name != "--help") {  // braces: EXPECT_* is an if-else of its own
        EXPECT_NE(specs.find("'*" + name + "["), std::string::npos) << command << " " << name << " (zsh)";
      }
    }
  }
  dir.write("brink.bash", bash.out);
  dir.write("_brink", zsh.out);
  EXPECT_EQ(test::run_in(dir.path(), "bash -n brink.bash").code, 0);
  if (test::run_in(dir.path(), "command -v zsh").code == 0) {
    EXPECT_EQ(test::run_in(dir.path(), "zsh -n _brink").code, 0);
  }
}

TEST(ShellCompletion, BashCompletesOptionsSubcommandsAndMethods) {
  test::Scratch dir;
  const auto bash = dir.brink("--generate bash");
  dir.write("brink.bash", bash.out);
  const auto complete = [&](const std::string& words, int cword) {
    return test::run_in(dir.path(), "bash -c 'source ./brink.bash; COMP_WORDS=(" + words + "); COMP_CWORD=" +
                                        std::to_string(cword) + "; _brink; echo \"${COMPREPLY[@]}\"'")
        .out;
  };
  EXPECT_EQ(complete("brink detect --particle-r", 2), "--particle-radius\n");
  EXPECT_EQ(complete("brink reconstruct --check-m", 2), "--check-mesh\n");
  EXPECT_EQ(complete("brink rec", 1), "reconstruct\n");
  std::string methods;
  for (Method m : all_methods()) {
    if (!methods.empty()) methods += " ";
    methods += method_name(m);
  }
  EXPECT_EQ(complete("brink eval --method \"\"", 3), methods + "\n");
  // After an option that takes a value: file names, not options.
  dir.write("frame.ply", "ply\n");
  EXPECT_EQ(complete("brink detect -o fr", 3), "frame.ply\n");
}

}  // namespace
}  // namespace brink
