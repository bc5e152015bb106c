// emit/c_like_emitter.h — the one printer core behind every target (Slang's CLikeSourceEmitter shape).
// It owns traversal, local naming, precedence, indentation, the function shell and the file layout;
// a target overrides only type names, literal spelling, its intrinsic table, and its file frame.
// Inline rule: a value the spec named becomes a local with that name; an unnamed value used more than
// once becomes a local unless it is one op over leaves and locals (then it is re-printed); everything
// else is inlined. No target sees a
// literal expression it could fold to another value than the IR's float evaluation (glslang folds in
// double, DXC evaluates HLSL literals in 64 bits): an expression over literals and PI is at most one
// operation that folds exactly, printed in parentheses inside a larger one (`(21.0 / 20.0) * (1.0 - F0)`);
// a longer chain, or a transcendental of literals, gets locals (`float t0 = 21.0 / 20.0;`).
// In precise mode (and exact-op mode) the locals are the plain form's, each `precise`, with the returned
// value and every call argument a local, so that every operation is in a precise local's expression.
// In fp16 and relaxed precision (EmitOptions::precision) the core spells types, constructors and literals
// from the target's PrecisionSpelling table, and names: a named constant (PI) takes the suffix
// _<precision> (PI_fp16) so that files of several precisions can be included together; a function keeps
// its name (an overload) unless the table says the language has no overload by precision (GLSL mediump
// float is float), then it takes the suffix too (D_GGX_relaxed). In fp16 a literal prints its
// half-rounded value, and a line whose literal changes in half says so in a comment.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "emit/emit_options.h"
#include "emit/table_sample.h"
#include "gen/ir/module.h"

namespace brdf::emit {

// One file's worth: the module (after passes), the term functions to emit, and their metadata.
struct EmitUnit {
  const ir::Module* module = nullptr;
  std::vector<uint32_t> term_functions;
  std::vector<const spec::TermInfo*> infos;  // parallel to term_functions
};

class CLikeEmitter {
 public:
  virtual ~CLikeEmitter() = default;
  std::string emit_file(const EmitUnit& unit, const EmitOptions& options);
  // The parameters |info|'s function has in this target's output for |options| (emit/table_sample.h).
  std::vector<EmittedParam> signature(const spec::TermInfo& info, const EmitOptions& options) const;
  // The name |f| has in a file of precision |p| (function_name below), for callers of the emitted code.
  std::string emitted_name(const ir::Function& f, spec::Precision p) const { return function_name(f, p); }
  // Shortest round-trip decimal that reads as a float literal ("1.0", "0.5", "1e-05").
  static std::string decimal(float v);
  // Function |f|'s name in the file of precision |p| (see symbol_name below): public for the verifier's
  // kernel wrappers, which call it.
  std::string function_name(const ir::Function& f, spec::Precision p) const;

 protected:
  // Per-target spelling of an intrinsic: a function name ("mix"), or a template where $0 is an operand
  // in argument position and $u0 an operand that must bind at least as tightly as a unary op.
  // $k0 and $k1 are the literals 0 and 1 spelled in the precision being emitted (0.0, 0.0hf).
  using IntrinsicTable = std::array<std::string_view, 64>;

  // How a target spells code in a precision other than fp32: a table, not code.
  struct PrecisionSpelling {
    std::string_view scalar;        // a declaration's scalar type: "half", "float16_t", "mediump float"
    std::string_view vector;        // a declaration's vector type, before its width: "half", "f16vec", "mediump vec"
    std::string_view constructor;   // a vector constructor, before its width: "half", "f16vec", "vec"
    std::string_view cast;          // a scalar conversion: "half", "float16_t", "float"
    std::string_view literal;       // a literal around its decimal, "{}" standing for it: "{}h", "half({}f)"
    std::string_view constant;      // a named constant's declaration, "{}" standing for name, then value
    bool suffix_functions = false;  // no overloads by precision: functions are named F_<precision>
    // The returned value and every call and comparison operand are locals (as when pinned, plus the
    // comparisons): a front end that gives an expression a precision only from the variable it is
    // assigned to (glslang's HLSL) sees every one.
    bool values_in_locals = false;
    // Every intrinsic's result is cast to the precision's type (half(max(x, y))): a front end without the
    // precision's overloads (glslang 12's HLSL has no half intrinsics) computes them in float.
    bool cast_intrinsics = false;
    // An intrinsic's operand that is a call or a constructor is a local: glslang 12's HLSL reads such a
    // half operand, converted implicitly to float, as 0 (exp(g(x)) is exp(0), length(half3(a * b, c, d))
    // is 0), but not a variable.
    bool intrinsic_operands_in_locals = false;
    std::string_view note;  // comment lines after the banner: what the includer must enable
  };

  virtual std::string type_name_impl(ir::Type t) const = 0;
  virtual std::string literal_impl(float v) const = 0;
  virtual const IntrinsicTable& intrinsics_impl() const = 0;
  virtual std::string file_begin_impl(const EmitOptions& o) const = 0;
  virtual std::string file_end_impl(const EmitOptions& o) const = 0;
  virtual std::string constant_decl_impl(const std::string& name, float value) const = 0;
  // Whether this frame defines |f| itself (false: the host engine already has it).
  virtual bool defines_impl(const ir::Function& f, const EmitOptions& o) const;
  virtual bool defines_symbols_impl(const EmitOptions& o) const;
  virtual std::string function_qualifier_impl() const { return ""; }
  virtual std::string precise_impl() const { return "precise "; }
  // How this target samples a table for |o|; nullptr: it takes a sampled value as an input (C++).
  virtual const TableSpelling* table_spelling_impl(const EmitOptions& o) const;
  // Real semantic exceptions (C++ has no swizzle syntax for several components). Return true if handled.
  virtual bool try_emit_swizzle_impl(const std::string& operand, uint32_t aux, ir::Type result, std::string& out) const;
  // The target's spelling of precision |p| (not Fp32), or nullptr when the target has none.
  virtual const PrecisionSpelling* precision_spelling_impl(spec::Precision p) const = 0;
  // The precision a term's signature is spelled in (its body is always in o.precision); default o.precision.
  virtual spec::Precision signature_precision_impl(const spec::TermInfo* info, const EmitOptions& o) const;

  // The spellings at precision |p| (Fp32: the _impl hooks' own), for the core and the targets' hooks.
  std::string type_name(ir::Type t, spec::Precision p) const;
  std::string constructor_name(ir::Type t, spec::Precision p) const;
  std::string literal(float v, spec::Precision p) const;
  // A named constant's (|symbol|) or a function's name in the file of precision |p|. A function without a
  // float parameter (Vis_Implicit()) cannot overload by precision: it takes the suffix in every language.
  std::string symbol_name(const std::string& symbol, spec::Precision p) const;
  // The precision of the file being emitted (set by emit_file), for hooks that take no options.
  spec::Precision precision() const { return precision_; }

 private:
  class FunctionPrinter;
  std::string emit_function(const ir::Module& m, uint32_t fn, const spec::TermInfo* info, const EmitOptions& o);
  // Table samples (emit/table_sample.cpp): the spelling in effect (none with o.sampled_as_inputs), the
  // parameter list, the comment that says what a sampled input is where it is taken, the declarations of
  // |info|'s tables not yet in |declared|, and the sample statements that open the body.
  const TableSpelling* table_spelling(const EmitOptions& o) const;
  std::string parameter_list(const ir::Function& f, const spec::TermInfo* info, const EmitOptions& o) const;
  std::string sampled_input_notes(const spec::TermInfo& info, const EmitOptions& o) const;
  std::string table_declarations(const spec::TermInfo& info, const EmitOptions& o,
                                 std::vector<std::string>& declared) const;
  std::string table_samples(const spec::TermInfo& info, const EmitOptions& o) const;
  const PrecisionSpelling& spelling(spec::Precision p) const;
  std::string constant_decl(const std::string& name, float value) const;
  spec::Precision precision_ = spec::Precision::Fp32;
};

}  // namespace brdf::emit
