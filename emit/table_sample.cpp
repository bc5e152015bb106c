// emit/table_sample.cpp — the printer core's part for table samples (emit/table_sample.h): signatures,
// file-scope declarations, the sample statements, and the note where a sampled value is an input.
#include <fmt/format.h>

#include <algorithm>

#include "emit/c_like_emitter.h"

namespace brdf::emit {

const TableSpelling* CLikeEmitter::table_spelling(const EmitOptions& o) const {
  return o.sampled_as_inputs ? nullptr : table_spelling_impl(o);
}

std::vector<EmittedParam> CLikeEmitter::signature(const spec::TermInfo& info, const EmitOptions& o) const {
  const TableSpelling* spelling = table_spelling(o);
  std::vector<EmittedParam> out;
  for (const spec::ParamInfo& p : info.params) {
    const spec::TableSample* sample = spelling ? info.sample_of(p.name) : nullptr;
    if (!sample) {
      out.push_back({EmittedParam::Value, p.name, p.type, ""});
      continue;
    }
    if (!spelling->file_scope) {
      out.push_back({EmittedParam::Texture, sample->texture, {}, std::string(spelling->texture_type)});
      if (!spelling->sampler_type.empty())
        out.push_back({EmittedParam::Sampler, sample->sampler, {}, std::string(spelling->sampler_type)});
    }
    for (const spec::ParamInfo& in : sample->inputs) out.push_back({EmittedParam::Value, in.name, in.type, ""});
  }
  return out;
}

std::string CLikeEmitter::parameter_list(const ir::Function& f, const spec::TermInfo* info,
                                         const EmitOptions& o) const {
  std::vector<EmittedParam> params;
  if (info)
    params = signature(*info, o);
  else
    for (const ir::Parameter& p : f.params) params.push_back({EmittedParam::Value, p.name, p.type, ""});
  std::string s;
  for (size_t i = 0; i < params.size(); ++i) {
    const EmittedParam& p = params[i];
    s += (i ? ", " : "") +
         (p.kind == EmittedParam::Value ? type_name(p.type, signature_precision_impl(info, o)) : p.type_name) + " " +
         p.name;
  }
  return s;
}

namespace {
// "float2(NoV, Roughness)": the coordinates as a vector of the target's type.
std::string coordinates(const spec::TableSample& s, const std::string& vector_type) {
  std::string uv = vector_type + "(";
  for (size_t k = 0; k < s.uv.size(); ++k) uv += (k ? ", " : "") + s.uv[k];
  return uv + ")";
}
}  // namespace

std::string CLikeEmitter::sampled_input_notes(const spec::TermInfo& info, const EmitOptions& o) const {
  if (table_spelling(o)) return "";
  std::string s;
  for (const spec::TableSample& t : info.samples)
    s += fmt::format("// {}: {} sampled at ({}), mip {}, .{}; the caller samples the table.\n", t.param, t.texture,
                     fmt::join(t.uv, ", "), t.lod, t.channels);
  return s;
}

std::string CLikeEmitter::table_declarations(const spec::TermInfo& info, const EmitOptions& o,
                                             std::vector<std::string>& declared) const {
  const TableSpelling* spelling = table_spelling(o);
  if (!spelling || !spelling->file_scope) return "";
  std::string s;
  for (const spec::TableSample& t : info.samples) {
    if (std::find(declared.begin(), declared.end(), t.texture) != declared.end()) continue;
    declared.push_back(t.texture);
    s += fmt::format("{} {};\n", spelling->texture_type, t.texture);
    if (!spelling->sampler_type.empty()) s += fmt::format("{} {};\n", spelling->sampler_type, t.sampler);
  }
  return s.empty() ? s : s + "\n";
}

std::string CLikeEmitter::table_samples(const spec::TermInfo& info, const EmitOptions& o) const {
  const TableSpelling* spelling = table_spelling(o);
  if (!spelling) return "";
  std::string s;
  for (const spec::ParamInfo& p : info.params) {
    const spec::TableSample* t = info.sample_of(p.name);
    if (!t) continue;
    const std::string sample = fmt::format(
        fmt::runtime(spelling->sample), fmt::arg("texture", t->texture), fmt::arg("sampler", t->sampler),
        fmt::arg("uv", coordinates(*t, type_name_impl(ir::Type::f32(2)))), fmt::arg("lod", literal_impl(t->lod)));
    // The table holds floats: a body of another precision converts the sampled value to its own type.
    if (o.precision == spec::Precision::Fp32)
      s += fmt::format("\t{} {} = {}.{};\n", type_name_impl(p.type), p.name, sample, t->channels);
    else
      s += fmt::format("\t{} {} = {}({}.{});\n", type_name(p.type, o.precision), p.name,
                       constructor_name(p.type, o.precision), sample, t->channels);
  }
  return s;
}

}  // namespace brdf::emit
