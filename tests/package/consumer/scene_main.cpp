// tests/package/consumer/scene_main.cpp — includes the C++ that brdfgen_generate wrote for scene.gltf
// (profile.json: api ue5, D_GGX for D) and calls the D term the scene needs: ue5's D_GGX takes a2.
#include <cmath>
#include <cstdio>

#include "brdf.h"

int main() {
  // At NoH = 1, a2 = 1/16: d = 1/16 exactly, so D = a2 / (float(pi) * d * d) = 16 / float(pi).
  const float value = brdf::D_GGX(0.0625f, 1.0f);
  const float expected = 16.0f / static_cast<float>(3.14159265358979323846);
  std::printf("D_GGX(a2 0.0625, 1) = %.9g (expected %.9g): %s\n", value, expected, value == expected ? "ok" : "WRONG");
  return value == expected ? 0 : 1;
}
