// libFuzzer target: NmpcConfig::fromYamlString and WbcConfig::fromYamlString on arbitrary
// bytes. Refusing with std::invalid_argument is the documented failure; any other exception,
// crash or sanitizer report is a finding. The loaders still let some yaml-cpp exceptions out
// (a key that is a list or a map); with PEDI_FUZZ_KNOWN_YAML_EXCEPTION=1 in the environment
// those are tolerated, so that a run looks for everything else.
#include <yaml-cpp/exceptions.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace {

bool yamlExceptionIsKnown() {
  static const bool known = [] {
    const char* v = std::getenv("PEDI_FUZZ_KNOWN_YAML_EXCEPTION");
    return v && std::strcmp(v, "1") == 0;
  }();
  return known;
}

template <class Load>
void fuzzOne(Load load) {
  try {
    load();
  } catch (const std::invalid_argument&) {
  } catch (const YAML::Exception&) {
    if (!yamlExceptionIsKnown()) throw;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  fuzzOne([&] { (void)pedi::NmpcConfig::fromYamlString(yaml); });
  fuzzOne([&] { (void)pedi::WbcConfig::fromYamlString(yaml); });
  return 0;
}
