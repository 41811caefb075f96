#include "sim/process/shell_words.hpp"

#include <stdexcept>

namespace rowsim {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n'; }

// Inside double quotes a backslash escapes only these (POSIX sh).
bool escapableInDoubleQuotes(char c) {
  return c == '\\' || c == '"' || c == '$' || c == '`' || c == '\n';
}

}  // namespace

std::vector<std::string> splitShellWords(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;  // a word has begun (an empty '' is a word)
  for (std::size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (isBlank(c)) {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\\') {
      if (++i == command.size()) {
        throw std::invalid_argument("a backslash ends the command: '" + command + "'");
      }
      if (command[i] != '\n') word += command[i];  // backslash-newline joins lines
    } else if (c == '\'') {
      const std::size_t end = command.find('\'', i + 1);
      if (end == std::string::npos) {
        throw std::invalid_argument("unterminated single quote in '" + command + "'");
      }
      word.append(command, i + 1, end - i - 1);
      i = end;
    } else if (c == '"') {
      for (++i;; ++i) {
        if (i == command.size()) {
          throw std::invalid_argument("unterminated double quote in '" + command + "'");
        }
        if (command[i] == '"') break;
        if (command[i] == '\\' && i + 1 < command.size() &&
            escapableInDoubleQuotes(command[i + 1])) {
          ++i;
          if (command[i] == '\n') continue;
        }
        word += command[i];
      }
    } else {
      word += c;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace rowsim
