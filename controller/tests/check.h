// A minimal test harness for rowguide, which must build with the standard
// library alone (no GoogleTest). Each test is a function taking a Checker;
// a Suite runs them, reports every failed check with file and line, and
// ends with "<n> passed, <m> failed" and a non-zero exit status on failure.
#ifndef ROWGUIDE_TESTS_CHECK_H
#define ROWGUIDE_TESTS_CHECK_H

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

namespace check {

// Collects the failures of one test.
class Checker {
 public:
  void expect(bool condition, const char* expression, const char* file, int line) {
    if (condition) return;
    failed_ = true;
    std::printf("  FAILED %s:%d: %s\n", file, line, expression);
  }

  void expect_near(double actual, double expected, double tolerance, const char* expression,
                   const char* file, int line) {
    // Written so that NaN fails.
    if (std::abs(actual - expected) <= tolerance) return;
    failed_ = true;
    std::printf("  FAILED %s:%d: %s: %.9g vs %.9g, off by %.3g > tolerance %.3g\n", file, line,
                expression, actual, expected, std::abs(actual - expected), tolerance);
  }

  bool failed() const { return failed_; }

 private:
  bool failed_ = false;
};

// Runs tests and counts them.
class Suite {
 public:
  template <typename Test>
  void run(const char* name, Test test) {
    Checker checker;
    try {
      test(checker);
    } catch (const std::exception& error) {
      checker.expect(false, (std::string("unexpected exception: ") + error.what()).c_str(), name,
                     0);
    } catch (...) {
      checker.expect(false, "unexpected non-standard exception", name, 0);
    }
    if (checker.failed()) {
      ++failed_;
      std::printf("FAIL %s\n", name);
    } else {
      ++passed_;
      std::printf("ok   %s\n", name);
    }
  }

  // Prints the summary line; the value to return from main.
  int finish() const {
    std::printf("%d passed, %d failed\n", passed_, failed_);
    return failed_ == 0 && passed_ > 0 ? 0 : 1;
  }

 private:
  int passed_ = 0;
  int failed_ = 0;
};

}  // namespace check

#define CHECK(checker, condition) (checker).expect((condition), #condition, __FILE__, __LINE__)
#define CHECK_NEAR(checker, actual, expected, tolerance) \
  (checker).expect_near((actual), (expected), (tolerance), #actual, __FILE__, __LINE__)

#endif  // ROWGUIDE_TESTS_CHECK_H
