// scene/glb_container.cpp — the .glb header and chunk walk (glTF 2.0 specification, section 4.4), little
// endian.
#include "scene/glb_container.h"

#include <fmt/format.h>
#include <cstdint>
#include <cstring>

#include "scene/scene_error.h"

namespace brdf::scene {

namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

uint32_t u32(std::string_view bytes, size_t at) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

}  // namespace

std::string_view glb_json_chunk(std::string_view bytes, const std::string& source) {
  auto fail = [&](const std::string& what) -> std::string_view { throw SceneError(source + ": " + what); };
  if (bytes.size() < 12)
    return fail(fmt::format("truncated .glb header: {} bytes (the header is 12 bytes)", bytes.size()));
  if (u32(bytes, 0) != kMagic)
    return fail(fmt::format("bad .glb magic 0x{:08x} (expected 0x{:08x}, \"glTF\")", u32(bytes, 0), kMagic));
  if (u32(bytes, 4) != 2)
    return fail(fmt::format(".glb container version {} (brdfgen reads version 2)", u32(bytes, 4)));
  if (u32(bytes, 8) != bytes.size())
    return fail(
        fmt::format("wrong .glb length: the header says {} bytes, the file has {}", u32(bytes, 8), bytes.size()));
  std::string_view json;
  for (size_t at = 12, index = 0; at < bytes.size(); ++index) {
    if (bytes.size() - at < 8)
      return fail(fmt::format("truncated chunk {} at byte {}: {} bytes left, a chunk header is 8", index, at,
                              bytes.size() - at));
    const uint32_t length = u32(bytes, at), type = u32(bytes, at + 4);
    if (length > bytes.size() - at - 8)
      return fail(fmt::format("truncated chunk {} at byte {}: its length is {} bytes, {} follow its header", index, at,
                              length, bytes.size() - at - 8));
    if (index == 0 && type != kJsonChunk)
      return fail(fmt::format("the first chunk has type 0x{:08x}, not JSON (0x{:08x})", type, kJsonChunk));
    if (index == 0) json = bytes.substr(at + 8, length);
    at += 8 + length;
  }
  if (json.data() == nullptr) return fail("no JSON chunk after the .glb header");
  return json;
}

std::string pack_glb(std::string_view json, std::string_view bin) {
  std::string j(json), b(bin);
  while (j.size() % 4) j.push_back(' ');
  while (b.size() % 4) b.push_back('\0');
  std::string out;
  put_u32(out, kMagic);
  put_u32(out, 2);
  put_u32(out, static_cast<uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size())));
  put_u32(out, static_cast<uint32_t>(j.size()));
  put_u32(out, kJsonChunk);
  out += j;
  if (!b.empty()) {
    put_u32(out, static_cast<uint32_t>(b.size()));
    put_u32(out, kBinChunk);
    out += b;
  }
  return out;
}

}  // namespace brdf::scene
