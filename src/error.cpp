#include "heron/error.hpp"

namespace heron {

std::string FormatInputError(const std::string& where, const std::string& subject,
                             const std::string& expected, const std::string& found) {
  std::string message = where;
  if (!subject.empty()) message += ": " + subject;
  message += ": expected " + expected + ", found " + found;
  return message;
}

void ThrowInputError(const std::string& where, const std::string& subject,
                     const std::string& expected, const std::string& found) {
  throw InputError(FormatInputError(where, subject, expected, found));
}

void ErrorList::Add(const std::string& where, const std::string& subject,
                    const std::string& expected, const std::string& found) {
  messages_.push_back(FormatInputError(where, subject, expected, found));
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
