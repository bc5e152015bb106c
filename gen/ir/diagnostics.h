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
class InternalCheck {
 public:
  InternalCheck(bool ok, const char* file, int line) : ok_(ok) {
    if (!ok_) msg_ << file << ":" << line << ": internal error: ";
  }
  template <class T>
  InternalCheck& operator<<(const T& v) {
    if (!ok_) msg_ << v;
    return *this;
  }
  ~InternalCheck() noexcept(false) {
    if (!ok_) throw std::logic_error(msg_.str());
  }

 private:
  bool ok_;
  std::ostringstream msg_;
};

}  // namespace brdf

#define internal_check(cond) ::brdf::InternalCheck((cond), __FILE__, __LINE__)
