// Catch2 v2 runner. Prints the RapidCheck parameters so every property run names its seed, and
// turns recorded skips into exit code 77 (CTest SKIP_RETURN_CODE; tests/test_support.hpp).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <string>

namespace packoracle::test {
static std::atomic<int> skipped{0};
void note_skip(const std::string& reason) {
  ++skipped;
  std::cout << "SKIP: " << reason << std::endl;
  WARN("SKIP: " << reason);
}
}  // namespace packoracle::test

int main(int argc, char* argv[]) {
  // flushed at once: a crashing property must still show its seed
  if (const char* rc = std::getenv("RC_PARAMS")) std::cout << "RC_PARAMS=" << rc << std::endl;
  const int rc = Catch::Session().run(argc, argv);
  if (rc == 0 && packoracle::test::skipped > 0) {
    std::cout << "SKIP: " << packoracle::test::skipped << " test(s) skipped; exit 77\n";
    return 77;
  }
  return rc;
}
