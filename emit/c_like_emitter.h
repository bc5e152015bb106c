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

 protected:
  // Per-target spelling of an intrinsic: a function name ("mix"), or a template where $0 is an operand
  // in argument position and $u0 an operand that must bind at least as tightly as a unary op.
  using IntrinsicTable = std::array<std::string_view, 64>;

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

  // Shortest round-trip decimal that reads as a float literal ("1.0", "0.5", "1e-05").
  static std::string decimal(float v);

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
};

}  // namespace brdf::emit
