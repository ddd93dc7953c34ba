// Invariant checks for bugs (never for bad user input: that gets a Result).
// A failed check prints the function, the expression and both values, then aborts.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace sf::detail {
[[noreturn]] inline void checkFailed(const char* func, const char* file, int line,
                                     const std::string& what) {
  std::fprintf(stderr, "%s:%d: %s: check failed: %s\n", file, line, func, what.c_str());
  std::abort();
}
template <class A, class B>
std::string describe(const char* ea, const char* op, const char* eb, const A& a, const B& b) {
  std::ostringstream s;
  s << ea << " " << op << " " << eb << " (" << a << " vs " << b << ")";
  return s.str();
}
}  // namespace sf::detail

#define SF_CHECK(cond)                                                              \
  do {                                                                              \
    if (!(cond)) ::sf::detail::checkFailed(__func__, __FILE__, __LINE__, #cond);    \
  } while (0)

#define SF_CHECK_OP_(a, op, b)                                                      \
  do {                                                                              \
    const auto& sf_a_ = (a);                                                        \
    const auto& sf_b_ = (b);                                                        \
    if (!(sf_a_ op sf_b_))                                                          \
      ::sf::detail::checkFailed(__func__, __FILE__, __LINE__,                       \
                                ::sf::detail::describe(#a, #op, #b, sf_a_, sf_b_)); \
  } while (0)

#define SF_CHECK_EQ(a, b) SF_CHECK_OP_(a, ==, b)
#define SF_CHECK_NE(a, b) SF_CHECK_OP_(a, !=, b)
#define SF_CHECK_LT(a, b) SF_CHECK_OP_(a, <, b)
#define SF_CHECK_LE(a, b) SF_CHECK_OP_(a, <=, b)
#define SF_CHECK_GT(a, b) SF_CHECK_OP_(a, >, b)
#define SF_CHECK_GE(a, b) SF_CHECK_OP_(a, >=, b)
