// The reader of a study's spec file (sim/app/files/spec_file.hpp): one table of
// keys reads the file, names the keys in its errors and writes their docs.

#include "sim/app/files/spec_file.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/core/input_error.hpp"

namespace rowsim::app {
namespace {

struct Read {
  std::vector<std::string> order;  // the keys read, in file order
};

std::vector<SpecFileKey> keys(Read& read) {
  auto note = [&read](const YAML::Node& key, const YAML::Node&) {
    read.order.push_back(key.Scalar());
  };
  return {{"base", {}, "a file", "where to start", "the scenario to start from", note},
          {"scenarios", {"scenario"}, "files", "what to run", "", note},
          {"budget", {}, "a number", "how much", "", note}};
}

std::string errorOf(const std::string& text) {
  Read read;
  try {
    readSpecFile("study.yaml", YAML::Load(text), keys(read), "a mapping with base");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SpecFile, ReadsEachKeyInFileOrderAndTakesAnAlias) {
  Read read;
  readSpecFile("study.yaml", YAML::Load("budget: 3\nscenario: a.yaml\nbase: b.yaml\n"), keys(read),
               "a mapping with base");
  EXPECT_EQ(read.order, (std::vector<std::string>{"budget", "scenario", "base"}));
}

TEST(SpecFile, NamesTheFileTheLineAndWhatIsExpected) {
  EXPECT_EQ(errorOf("- a\n- b\n"), "study.yaml: expected a mapping with base");
  EXPECT_EQ(errorOf("base: b.yaml\nseeds: 3\n"),
            "study.yaml:2: unknown key 'seeds'; expected base, scenarios or budget");
  EXPECT_EQ(errorOf("budget: 3\n"), "study.yaml: missing 'base': the scenario to start from");
  EXPECT_NE(errorOf("base: a\nbase: b\n").find("study.yaml"), std::string::npos);
}

TEST(SpecFile, ItsDocsAreOneRowAKeyWithItsAliasesAndWhetherItIsRequired) {
  Read read;
  const std::string md = specFileKeysMarkdown(keys(read));
  EXPECT_NE(md.find("| `base` | a file | yes | where to start |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `scenarios` (or `scenario`) | files | no | what to run |"),
            std::string::npos)
      << md;
  EXPECT_EQ(specKeyList(keys(read)), "base, scenarios or budget");
}

}  // namespace
}  // namespace rowsim::app
