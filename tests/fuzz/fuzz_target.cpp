// One libFuzzer target: HERBERT_FUZZ_TARGET names which loader (tests/fuzz/CMakeLists.txt
// builds one executable per loader). An exception other than the loader's documented
// rejection escapes and libFuzzer reports it as a crash, with the input that caused it.

#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  herbert::fuzz::feed(herbert::fuzz::Target::HERBERT_FUZZ_TARGET, {reinterpret_cast<const char*>(data), size});
  return 0;
}
