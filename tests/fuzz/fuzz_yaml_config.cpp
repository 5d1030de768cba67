// libFuzzer target: NmpcConfig::fromYamlString and WbcConfig::fromYamlString on arbitrary
// bytes. Refusing with std::invalid_argument is the documented failure; any other exception
// (a yaml-cpp one included), crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace {

template <class Load>
void fuzzOne(Load load) {
  try {
    load();
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  fuzzOne([&] { (void)pedi::NmpcConfig::fromYamlString(yaml); });
  fuzzOne([&] { (void)pedi::WbcConfig::fromYamlString(yaml); });
  return 0;
}
