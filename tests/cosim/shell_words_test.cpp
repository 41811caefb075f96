// exec:COMMAND is split as a POSIX shell splits words, without a shell.

#include "sim/process/shell_words.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace rowsim {
namespace {

using Words = std::vector<std::string>;

TEST(ShellWords, BlanksSeparateWords) {
  EXPECT_EQ(splitShellWords("python3  client.py\t--listen 127.0.0.1:0 "),
            (Words{"python3", "client.py", "--listen", "127.0.0.1:0"}));
  EXPECT_EQ(splitShellWords(""), Words{});
  EXPECT_EQ(splitShellWords("   "), Words{});
}

TEST(ShellWords, SingleQuotesKeepEverythingLiteral) {
  EXPECT_EQ(splitShellWords(R"(sh -c 'echo "$HOME" \n')"),
            (Words{"sh", "-c", R"(echo "$HOME" \n)"}));
  EXPECT_EQ(splitShellWords("a '' b"), (Words{"a", "", "b"}));
}

TEST(ShellWords, DoubleQuotesKeepBlanksAndEscapeOnlyFiveCharacters) {
  EXPECT_EQ(splitShellWords(R"("my controller" "a\"b" "c\\d" "e\$f" "g\nh")"),
            (Words{"my controller", "a\"b", "c\\d", "e$f", "g\\nh"}));
}

TEST(ShellWords, ABackslashOutsideQuotesEscapesAnyCharacter) {
  EXPECT_EQ(splitShellWords(R"(my\ controller \'x \\)"), (Words{"my controller", "'x", "\\"}));
  EXPECT_EQ(splitShellWords("one\\\ntwo"), (Words{"onetwo"}));
}

TEST(ShellWords, QuotedPartsJoinTheirWord) {
  EXPECT_EQ(splitShellWords(R"(a'b c'"d e"f)"), (Words{"ab cd ef"}));
}

TEST(ShellWords, NothingIsExpanded) {
  EXPECT_EQ(splitShellWords("ls *.so ~ $HOME | wc > out"),
            (Words{"ls", "*.so", "~", "$HOME", "|", "wc", ">", "out"}));
}

TEST(ShellWords, UnterminatedQuotesAndATrailingBackslashAreRefused) {
  EXPECT_THROW(splitShellWords("python3 'client.py"), std::invalid_argument);
  EXPECT_THROW(splitShellWords("python3 \"client.py"), std::invalid_argument);
  EXPECT_THROW(splitShellWords("python3 client.py\\"), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim
