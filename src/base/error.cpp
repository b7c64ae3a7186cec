#include "heron/base/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace heron {

std::string FormatInputError(const std::string& where, const std::string& subject,
                             const std::string& expected, const std::string& found) {
  std::string message = where;
  if (!subject.empty()) message += ": " + subject;
  message += ": expected " + expected + ", found " + found;
  return message;
}

std::string FormatDouble(double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void ThrowInputError(const std::string& where, const std::string& subject,
                     const std::string& expected, const std::string& found) {
  throw InputError(FormatInputError(where, subject, expected, found));
}

void ErrorList::Add(const std::string& where, const std::string& subject,
                    const std::string& expected, const std::string& found) {
  std::string message = FormatInputError(where, subject, expected, found);
  // One defect seen from two places (both axes of a grid) is reported once.
  if (std::find(messages_.begin(), messages_.end(), message) == messages_.end())
    messages_.push_back(std::move(message));
}

void ErrorList::ThrowIfAny() const {
  if (messages_.empty()) return;
  std::string text;
  for (const auto& m : messages_) {
    if (!text.empty()) text += '\n';
    text += m;
  }
  throw InputError(text);
}

}  // namespace heron
