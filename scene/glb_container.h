// scene/glb_container.h — the binary glTF container (.glb): a 12-byte header (magic "glTF", version 2, total
// length), a JSON chunk, and optional further chunks (BIN), read by hand; only the JSON chunk is kept.
#pragma once
#include <string>
#include <string_view>

namespace brdf::scene {

// The JSON chunk of the .glb |bytes| (a view into them). Throws SceneError naming |source| for a bad magic,
// a container version other than 2, a header length that is not the file's, a chunk that runs past the
// end, and a first chunk that is not JSON.
std::string_view glb_json_chunk(std::string_view bytes, const std::string& source);

// |json| packed as a .glb, padded with spaces to 4 bytes, plus a BIN chunk of |bin| when it is not empty
// (padded with zeros): what the glTF specification writes; the tests and the benchmark build files with it.
std::string pack_glb(std::string_view json, std::string_view bin = {});

}  // namespace brdf::scene
