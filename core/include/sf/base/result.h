// Result<T>: a value or a located, actionable error message. Core never throws across its
// public interface for bad *input*; it returns one of these (bugs use SF_CHECK instead).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace sf {

struct Error {
  std::string message;  // one line, already carrying its location ("file:line: ...")

  static Error at(const std::string& where, const std::string& what) {
    return Error{where.empty() ? what : where + ": " + what};
  }
  static Error at(const std::string& file, int line, const std::string& what) {
    return Error{file + ":" + std::to_string(line) + ": " + what};
  }
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}      // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }
  T& operator*() & { return std::get<0>(v_); }
  const T& operator*() const& { return std::get<0>(v_); }

  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result<void>
struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() { return Ok{}; }

}  // namespace sf

// Propagate an error from an expression returning Result<...>.
#define SF_TRY(expr)                                    \
  do {                                                  \
    auto sf_try_r_ = (expr);                            \
    if (!sf_try_r_.ok()) return sf_try_r_.error();      \
  } while (0)

#define SF_CONCAT_INNER_(a, b) a##b
#define SF_CONCAT_(a, b) SF_CONCAT_INNER_(a, b)
// auto x = SF_TRY_ASSIGN(loadThing(...));  is spelled  SF_ASSIGN(x, loadThing(...));
#define SF_ASSIGN(lhs, expr)                                      \
  auto SF_CONCAT_(sf_r_, __LINE__) = (expr);                      \
  if (!SF_CONCAT_(sf_r_, __LINE__).ok()) return SF_CONCAT_(sf_r_, __LINE__).error(); \
  lhs = std::move(SF_CONCAT_(sf_r_, __LINE__)).value()
