// Input errors: every rejection of a case names where (file:line:columns for
// a card deck, file: key.path for TOML), what was expected and what was found.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace heron {

class InputError : public std::runtime_error {
 public:
  // `message` is the complete, one-line (or, for several violations,
  // one-line-each) text shown to the user.
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// "<where>: <subject>: expected <expected>, found <found>"
std::string FormatInputError(const std::string& where, const std::string& subject,
                             const std::string& expected, const std::string& found);

// `value` printed with a printf format for one double ("%.4g").
std::string FormatDouble(double value, const char* format);

// Shortest text that reads back as the same double ("8.5344", "nan", "-inf"),
// for the "found" part of a message.
std::string FormatNumber(double value);

[[noreturn]] void ThrowInputError(const std::string& where, const std::string& subject,
                                  const std::string& expected, const std::string& found);

// An error caught where a process reports it: exit code 2 for an
// InputError, 1 for any other failure, 0 for none.
struct Failure {
  int code = 0;
  std::string message;
};

// The exit status of a run that wrote its outputs but whose convergence
// criterion failed at some observer (0 success, 1 failure, 2 bad input).
inline constexpr int kNotConvergedStatus = 3;

// Runs `f`, turning an exception into a Failure.
template <typename F>
Failure CaptureFailure(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {2, e.what()};
  } catch (const std::exception& e) {
    return {1, e.what()};
  }
  return {};
}

// Collects violations, then throws them as one InputError (one per line).
class ErrorList {
 public:
  void Add(const std::string& where, const std::string& subject, const std::string& expected,
           const std::string& found);
  void AddMessage(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  void ThrowIfAny() const;

 private:
  std::vector<std::string> messages_;
};

}  // namespace heron
