// tests/package/consumer/main.cpp — includes the C++ that brdfgen_generate wrote and checks D_GGX
// against its closed form, computed here in double: D = a2 / (pi ((a2 - 1) NoH^2 + 1)^2), a2 = r^4.
#include <cmath>
#include <cstdio>

#include "brdf.h"

int main() {
  const double pi = 3.14159265358979323846;
  // At NoH = 1, with Roughness 0.5 (a2 = 1/16), every float operation but the last two is exact:
  // d = 1/16, so D = a2 / (float(pi) * d * d) = 16 / float(pi), rounded once.
  const float at_peak = brdf::D_GGX(0.5f, 1.0f);
  const float expected_at_peak = 16.0f / static_cast<float>(pi);
  // Elsewhere within a few ULPs of the exact value.
  const float r = 0.5f, noh = 0.8f;
  const double a2 = std::pow(double(r), 4.0), t = (a2 - 1) * double(noh) * double(noh) + 1;
  const double exact = a2 / (pi * t * t);
  const float value = brdf::D_GGX(r, noh);
  const bool ok = at_peak == expected_at_peak && std::fabs(value - exact) <= 4 * std::ldexp(exact, -23);
  std::printf("D_GGX(0.5, 1) = %.9g (expected %.9g), D_GGX(0.5, 0.8) = %.9g (exact %.9g): %s\n", at_peak,
              expected_at_peak, value, exact, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
