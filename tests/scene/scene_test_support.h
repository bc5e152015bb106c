// tests/scene/scene_test_support.h — the scene tests' helpers: the sample scenes (tests/fixtures/scenes),
// a minimal glTF around a materials array, and the message of a SceneError.
#pragma once
#include <doctest/doctest.h>

#include <string>

#include "scene/scene_error.h"
#include "scene/scene_file.h"
#include "scene/scene_needs.h"
#include "scene/scene_profile.h"
#include "tests/support/test_support.h"

namespace brdf::test {

inline std::string scene_path(const std::string& name) { return source_path("tests/fixtures/scenes/" + name); }

inline scene::Scene sample_scene(const std::string& name) { return scene::read_scene_file(scene_path(name)); }

// A glTF 2.0 document whose materials array is |materials| (JSON text); more top-level members in |extra|.
inline std::string gltf_with(const std::string& materials, const std::string& extra = "") {
  return "{\n  \"asset\": {\"version\": \"2.0\"},\n" + extra + "  \"materials\": " + materials + "\n}\n";
}

// The message of the SceneError that |f| throws; "" (and a failed check) when it throws none.
template <class F>
std::string scene_error(F&& f) {
  try {
    f();
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  FAIL_CHECK("no SceneError thrown");
  return "";
}

inline scene::Range R(double lo, double hi) { return {lo, hi}; }

}  // namespace brdf::test
