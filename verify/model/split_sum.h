// verify/model/split_sum.h — the reference model of EnvBRDFApprox and EnvBRDFApproxNonmetal (TERMS.md's last
// table): the split-sum pre-integrated specular pair [Karis 2013], computed by numerical integration.
// With GGX (alpha = Roughness², isotropic), the exact height-correlated Smith visibility (Vis_SmithJoint,
// a2 = alpha²) and Schlick's Fresnel, the directional albedo of the specular lobe at N·V is
//   ∫ D·Vis·F·NoL dL = F0·A + B,  A = ∫ D·Vis·(1 − Fc)·NoL dL,  B = ∫ D·Vis·Fc·NoL dL,  Fc = (1 − VoH)^5,
// integrated with GGX importance sampling (pdf D·NoH / (4 VoH)) over a Hammersley set: each sample adds
// 4·Vis·NoL·VoH/NoH times (1 − Fc) to A and Fc to B. In double throughout; at Roughness → 0 it tends to the
// mirror's A = 1 − (1 − NoV)^5, B = (1 − NoV)^5.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace brdf::verify {

// The reference name the environment terms give this model in the spec (spec/terms/environment.cpp).
inline constexpr const char* kSplitSumReference = "split-sum pre-integrated GGX Smith Schlick";

struct SplitSum {
  double a = 0, b = 0;  // the scale of F0 and the bias
};

// The pair at (Roughness, NoV), NoV in (0, 1], with |samples| Hammersley directions.
SplitSum integrate_split_sum(double roughness, double nov, uint32_t samples = 4096);

// The model of EnvBRDFApprox(SpecularColor, Roughness, NoV), one colour channel: F0·A + B. (Unreal's own
// table-based EnvBRDF adds B only where SpecularColor.g is above 2%: that is a shading choice of the
// approximation, not of the model.)
double split_sum_reflectance(double f0, double roughness, double nov, uint32_t samples = 4096);

// A size × size table: texel (i, j) holds the pair at NoV = (i + 0.5)/size, Roughness = (j + 0.5)/size
// (row j, column i: u = NoV, v = Roughness, as Unreal samples PreIntegratedGF).
struct SplitSumTable {
  int size = 0;
  std::vector<SplitSum> texels;  // row-major: texels[j * size + i]
};
SplitSumTable split_sum_table(int size, uint32_t samples = 1024);

// The table as a DDS file (DXGI_FORMAT_R32G32_FLOAT, one mip level, DX10 header): R = A, G = B. DDS because
// Unreal, DirectXTex, and most engines' texture loaders read it without conversion, and R32G32_FLOAT keeps
// the integration's precision (an engine may convert to R16G16 on import). Returns the file's bytes.
std::vector<uint8_t> split_sum_dds(const SplitSumTable& t);

}  // namespace brdf::verify
