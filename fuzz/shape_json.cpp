// fuzz_shape_json — a shape document through parse_json_exact + read_shape (§1.1, docs/formats.md).
// Invariants: the validated polygon has a CCW outer ring and CW holes, positive area, no duplicate
// consecutive vertices; written back with to_json/dump it re-reads (decimal model) to the same polygon.
#include <string>

#include "fuzz/fuzz_common.hpp"
#include "packoracle/json_io.hpp"

using namespace packoracle;

namespace {
void check_ring(const Ring& r, int sign) {
  FUZZ_CHECK(r.size() >= 3, "ring with fewer than 3 vertices");
  FUZZ_CHECK(sgn(twice_signed_area(r)) == sign, "ring orientation not normalised");
  for (size_t i = 0; i < r.size(); ++i) FUZZ_CHECK(r[i] != r[(i + 1) % r.size()], "duplicate consecutive vertex");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 8192) return 0;
  const NumberModel models[] = {NumberModel::decimal, NumberModel::binary64, NumberModel::binary32};
  const NumberModel model = models[size % 3];  // from the size: seed files are used as they are
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzz::guarded([&] {
    const Polygon p = read_shape(parse_json_exact(text, "fuzz"), model, 0, "fuzz");
    check_ring(p.outer, 1);
    for (const Ring& h : p.holes) check_ring(h, -1);
    FUZZ_CHECK(area(p) > 0, "validated shape with area <= 0");
    const std::string again = dump(to_json(p));
    Polygon q;
    try {
      q = read_shape(parse_json_exact(again, "again"), NumberModel::decimal, 0, "again");
    } catch (const Error& e) {
      std::fprintf(stderr, "re-read failed: %s\n%s\n", e.what(), again.c_str());
      std::abort();
    }
    FUZZ_CHECK(q.outer == p.outer && q.holes == p.holes, "shape does not round-trip through its JSON");
  });
}
