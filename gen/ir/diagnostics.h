// gen/ir/diagnostics.h — the two kinds of error: numbered user diagnostics (a term author's mistake in the
// DSL, a bad option) and internal invariants (a bug in brdfgen), in the style of Slang and Halide.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

namespace brdf {

// Stable diagnostic ids: a test or a user can grep for "BRDF0003".
enum class Diag : int {
  TypeMismatch = 1,      // operands of an op have incompatible types
  BadSwizzle = 2,        // a swizzle component past the vector's width
  BadArity = 3,          // an op or helper called with the wrong number of arguments
  TraceOutsideTerm = 4,  // a DSL value created with no trace in progress
  TermSignature = 5,     // a term's metadata does not match its definition
};

class DslError : public std::runtime_error {
 public:
  DslError(Diag id, const std::string& what);
  Diag id() const { return id_; }

 private:
  Diag id_;
};

// internal_check(cond) << "why": throws std::logic_error with the streamed text when |cond| is false.
// Nothing is built when |cond| holds (glog's voidify shape), so checks are free on hot paths.
class InternalCheck {
 public:
  InternalCheck(const char* file, int line) { msg_ << file << ":" << line << ": internal error: "; }
  template <class T>
  InternalCheck& operator<<(const T& v) {
    msg_ << v;
    return *this;
  }
  [[noreturn]] void raise() const { throw std::logic_error(msg_.str()); }

 private:
  std::ostringstream msg_;
};
struct InternalCheckVoidify {
  // & binds looser than <<, so the whole streamed message is built first.
  [[noreturn]] void operator&(const InternalCheck& c) const { c.raise(); }
};

}  // namespace brdf

#define internal_check(cond) \
  (cond) ? (void)0 : ::brdf::InternalCheckVoidify() & ::brdf::InternalCheck(__FILE__, __LINE__)
