// Catch2 v2 runner. Prints the RapidCheck parameters so every property run names its seed.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[]) {
  if (const char* rc = std::getenv("RC_PARAMS")) std::cout << "RC_PARAMS=" << rc << "\n";
  return Catch::Session().run(argc, argv);
}
