// fuzz/layout_harness.hpp — the layout-format harnesses (fuzz_layout_packoracle / _jagua / _frahan):
// certify::read_layouts on the input with the format forced, then structural invariants of every
// Layout; small layouts are also certified and the report re-checked (certify_check.hpp).
#pragma once
#include <unistd.h>

#include <fstream>
#include <string>

#include "fuzz/certify_check.hpp"
#include "packoracle/layout_formats.hpp"
#include "src/io/sparrow_reader.hpp"
#include "tests/layout_dump.hpp"

namespace fuzz {

inline void check_layout(const packoracle::certify::Layout& L) {
  using namespace packoracle;
  for (const auto& it : L.items) FUZZ_CHECK(area(it.shape) > 0, "item type with area <= 0");
  for (const auto& c : L.containers) FUZZ_CHECK(area(c.shape) > 0, "container with area <= 0");
  for (const auto& pl : L.placements) {
    FUZZ_CHECK(pl.placed || pl.item < L.items.size(), "placement of an item type that does not exist");
    FUZZ_CHECK(pl.container < L.containers.size() || L.containers.empty(), "placement in a container that does not exist");
  }
  if (L.kind != certify::LayoutKind::bins) FUZZ_CHECK(L.containers.size() <= 1, "strip/sheet layout with several containers");
}

// `split`: the input is INSTANCE "\n===SOLUTION===\n" SOLUTION (jagua-rs), the instance goes to a
// temporary file named by ReadRequest::instance_path; without the separator only a combined
// document is read (an "instance" path inside the input is never followed: no file access).
inline int run_layout(const uint8_t* data, size_t size, packoracle::certify::InputFormat format, bool split) {
  using namespace packoracle;
  if (size < 1 || size > 65536) return 0;
  const NumberModel models[] = {NumberModel::decimal, NumberModel::binary64, NumberModel::binary32};
  // the options come from the size, so a seed file is used as it is (no header byte)
  const NumberModel model = models[size % 3];
  const bool forbid_touching = (size / 3) % 2;
  std::string text(reinterpret_cast<const char*>(data), size);
  return guarded([&] {
    certify::ReadRequest rq;
    rq.layout_path = "fuzz.json";
    rq.format = format;
    rq.numbers = model;
    if (split) {
      static const std::string sep = "\n===SOLUTION===\n";
      const size_t at = text.find(sep);
      if (at != std::string::npos) {
        static const std::string path = "/tmp/packoracle-fuzz-instance." + std::to_string(getpid()) + ".json";
        std::ofstream(path, std::ios::binary) << text.substr(0, at);
        rq.instance_path = path;
        text = text.substr(at + sep.size());
      } else {
        rq.instance_path = "/nonexistent/packoracle-fuzz-instance.json";
      }
    }
    // the direct sparrow reader (issue #12 goal B) answers only where the DOM reader gives the
    // same Layout; it never throws
    std::optional<certify::Layout> direct;
    if (format == certify::InputFormat::jagua) direct = certify::detail::read_sparrow_direct(rq, text);
    std::vector<certify::Layout> layouts;
    try {
      const Json doc = parse_json_exact(text, "fuzz.json");
      if (split && !rq.instance_path->rfind("/nonexistent", 0) && doc.is_object() && doc.contains("items") &&
          doc.contains("solution")) {
        rq.instance_path.reset();  // a combined instance + solution document (not the direct reader's)
        direct.reset();
      }
      layouts = certify::read_layouts(doc, rq);
    } catch (const Error&) {
      FUZZ_CHECK(!direct, "the direct sparrow reader answered where the DOM reader refused");
      throw;
    }
    if (direct)
      FUZZ_CHECK(layouts.size() == 1 && test::layout_dump(*direct) == test::layout_dump(layouts[0]),
                 "the direct sparrow reader and the DOM reader read different layouts");
    for (const certify::Layout& L : layouts) {
      check_layout(L);
      if (!small_layout(L, 160)) continue;
      certify::Options opt;
      opt.touching = forbid_touching ? certify::Touching::forbidden : certify::Touching::allowed;
      opt.mpfr_bits = 64;
      check_report(L, certify::certify(L, opt));
    }
  });
}

}  // namespace fuzz
