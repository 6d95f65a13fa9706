// Errors as values at module boundaries: Error names where (file, line,
// column) and what; Result<T> holds a T or an Error.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace atomplan {

struct Error {
  std::string message;
  std::string file;  // empty when the input was not a file
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
  // A limit (time, memory, a stop request) ended the work: not bad input.
  bool limit = false;

  // "file:line:column: message", leaving out what is unknown.
  std::string to_string() const {
    std::string where = file;
    if (line > 0) {
      where += (where.empty() ? "" : ":") + std::to_string(line) + ":" + std::to_string(column);
    }
    return where.empty() ? message : where + ": " + message;
  }
};

template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  T* operator->() { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Result<Ok>;

}  // namespace atomplan
