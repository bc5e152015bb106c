// verify/model/split_sum.cpp — the split-sum integration and its DDS table (see split_sum.h).
#include "verify/model/split_sum.h"

#include <bit>
#include <cmath>
#include <numbers>

namespace brdf::verify {
namespace {

// The radical inverse in base 2 of |i| (Van der Corput): the second Hammersley coordinate.
double radical_inverse(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return i / 4294967296.0;
}

double vis_smith_joint(double a2, double nov, double nol) {
  const double sv = nol * std::sqrt(nov * (nov - nov * a2) + a2);
  const double sl = nov * std::sqrt(nol * (nol - nol * a2) + a2);
  return 0.5 / (sv + sl);
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
}

}  // namespace

SplitSum integrate_split_sum(double roughness, double nov, uint32_t samples) {
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  // V in the x-z plane, N = z.
  const double vx = std::sqrt(1 - nov * nov), vz = nov;
  SplitSum s;
  for (uint32_t i = 0; i < samples; ++i) {
    const double u = (i + 0.5) / samples, v = radical_inverse(i);
    // GGX half vector: cos²θ = (1 − v) / (1 + (a2 − 1) v), φ = 2π u.
    const double phi = 2 * std::numbers::pi * u;
    const double cos_t = std::sqrt((1 - v) / (1 + (a2 - 1) * v)), sin_t = std::sqrt(1 - cos_t * cos_t);
    const double hx = sin_t * std::cos(phi), hz = cos_t;  // (hy does not enter V·H or L.z: V has no y)
    const double voh = vx * hx + vz * hz;
    const double lz = 2 * voh * hz - vz;  // L = 2 (V·H) H − V; NoL = L.z
    if (lz <= 0 || voh <= 0) continue;
    const double g = 4 * vis_smith_joint(a2, nov, lz) * lz * voh / hz;
    const double fc = std::pow(1 - voh, 5);
    s.a += (1 - fc) * g;
    s.b += fc * g;
  }
  s.a /= samples;
  s.b /= samples;
  return s;
}

double split_sum_reflectance(double f0, double roughness, double nov, uint32_t samples) {
  const SplitSum s = integrate_split_sum(roughness, nov, samples);
  return f0 * s.a + s.b;
}

SplitSumTable split_sum_table(int size, uint32_t samples) {
  SplitSumTable t{size, {}};
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) t.texels.push_back(integrate_split_sum((j + 0.5) / size, (i + 0.5) / size, samples));
  return t;
}

std::vector<uint8_t> split_sum_dds(const SplitSumTable& t) {
  const uint32_t n = static_cast<uint32_t>(t.size);
  std::vector<uint8_t> out;
  put32(out, 0x20534444);  // "DDS "
  // DDS_HEADER: size, flags (caps | height | width | pixelformat | pitch), height, width, pitch, depth, mips.
  put32(out, 124);
  put32(out, 0x1 | 0x2 | 0x4 | 0x1000 | 0x8);
  put32(out, n);
  put32(out, n);
  put32(out, n * 8);
  put32(out, 0);
  put32(out, 1);
  for (int k = 0; k < 11; ++k) put32(out, 0);  // reserved
  // DDS_PIXELFORMAT: size, flags (FOURCC), "DX10", then unused bit counts and masks.
  put32(out, 32);
  put32(out, 0x4);
  put32(out, 0x30315844);
  for (int k = 0; k < 5; ++k) put32(out, 0);
  put32(out, 0x1000);  // caps: texture
  for (int k = 0; k < 4; ++k) put32(out, 0);
  // DDS_HEADER_DXT10: DXGI_FORMAT_R32G32_FLOAT (16), TEXTURE2D (3), misc 0, array size 1, alpha mode 0.
  put32(out, 16);
  put32(out, 3);
  put32(out, 0);
  put32(out, 1);
  put32(out, 0);
  for (const SplitSum& s : t.texels) {
    put32(out, std::bit_cast<uint32_t>(static_cast<float>(s.a)));
    put32(out, std::bit_cast<uint32_t>(static_cast<float>(s.b)));
  }
  return out;
}

}  // namespace brdf::verify
