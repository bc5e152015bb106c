// verify/device/device_deviation.h — a known device deviation: a driver's op that leaves its Vulkan precision bound
// over a measured input range by at most a measured excess. The file format (JSON, README "Known device
// deviations"), its parser, the built-in entries, and which entries apply to a device. What a deviation
// does to a failing sample is verify/run/deviation_waiver.h.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gen/ir/op.h"
#include "verify/device/vulkan_context.h"

namespace brdf::verify {

// A malformed deviations file: what() is one line naming the file and, where the JSON parser gives it,
// the line and column ("dev.json:3:14: ..."), else the entry's path in the document
// ("dev.json: deviations[0].op: unknown op 'exp3' ...").
class DeviationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DeviceDeviation {
  // The device: VkPhysicalDeviceDriverProperties::driverName, compared exactly ("llvmpipe"), and an
  // inclusive range of driver versions ("" leaves that end open), compared component by component as
  // numbers (22.3 is 22.3.0) with driver_version() of the device.
  std::string driver;
  std::string version_min, version_max;
  ir::Op op = ir::Op::Exp2;  // an op whose Vulkan bound is in ULPs and can be widened: exp, exp2
  // The op's input values x covered: lo <= x <= hi, each end read as the nearest float (as written; the
  // float's shortest decimal, as bench_exp2_probe prints it, names that float exactly).
  double lo = 0, hi = 0;
  double excess_ulp = 0;  // the most ULPs a result lies beyond the op's bound there (> 0)
  std::string note;       // the evidence: how it was measured, the worst input
  std::string source;     // "built-in", or the file it came from

  bool operator==(const DeviceDeviation&) const = default;
};

// The driver version of a device: the first dotted number (digits and dots, at least one dot) in its
// driverInfo: Mesa's "Mesa 22.3.6 (LLVM 15.0.6)" gives "22.3.6". driverVersion is not used: its
// encoding is the vendor's (lavapipe reports 1). "" when driverInfo holds none.
std::string driver_version(const DeviceInfo& device);

// Whether |d| names this device: its driver name, and its version inside the range (an entry with a
// version range never matches a device whose version is unknown).
bool applies_to(const DeviceDeviation& d, const DeviceInfo& device);

// The entries of a deviations document (README "Known device deviations"); |source| names it in errors
// and in each entry. Throws DeviationError.
std::vector<DeviceDeviation> parse_deviations(std::string_view json_text, const std::string& source);
// The same for a file; an unreadable file is a DeviationError too ("cannot read deviations file ...").
std::vector<DeviceDeviation> load_deviations(const std::string& path);

// The entries brdfgen knows: lavapipe's exp2 and exp (bench/README.md, section 6), parsed once from the
// document in device_deviation.cpp.
const std::vector<DeviceDeviation>& builtin_deviations();

// "llvmpipe 22.3.6 exp2 x in [-0.0992, -0.0404]: up to 0.34 ULP beyond the bound" (numbers as written).
std::string describe(const DeviceDeviation& d);

}  // namespace brdf::verify
