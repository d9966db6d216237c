#pragma once
// Errors that reach the user as one line: "<tool>: error: <where>: <what>".
#include <stdexcept>
#include <string>

namespace gs {

// Bad data or a failed computation: exit code 1. `where` names the file and, for structured
// input, a JSON pointer or a line and column ("map.json: /resolution").
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  Error(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
};

// Bad command line: exit code 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace gs
