// packoracle/nest_json.hpp — instance reader and result writers of `packoracle nest` (issue #8,
// docs/nest.md §6). The kernel (nest.hpp) builds a typed NestResult; these only read and format.
// Number model: exact rationals; output numbers are "p/q" strings with a double beside them, except
// in the jagua-rs solution, whose numbers are JSON decimal literals (exact: every finite decimal is
// written with all its digits) or, for a rational without a finite decimal, a "p/q" string.
#pragma once
#include <optional>
#include <string>

#include "packoracle/json_io.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/nest.hpp"

namespace packoracle::nest {

struct Instance {
  certify::Layout layout;            // placements empty
  std::string path;                  // as given
  certify::InputFormat format = certify::InputFormat::automatic;  // detected
  std::optional<Rational> spacing;   // Frahan fixtures: the spacing the fixture states (echo only)
};
// Reads a jagua-rs/sparrow instance (SPP or BPP; a solution or ExtSPOutput is read as its instance),
// a Frahan fixture's instance part (sheet, parts with quantity, rotations_deg), or packoracle's own
// layout document (placements optional and ignored). Throws Error (exit 3).
Instance read_instance(const std::string& path, certify::InputFormat format, NumberModel numbers);

// The result document printed on stdout (key order documented in docs/nest.md §6).
OrderedJson to_json(const NestResult& r, const Instance& inst);
// packoracle's layout document of bin `bin` (strips and sheets: bin 0), which `packoracle certify`
// reads back; demand = copies placed (docs/nest.md §5).
OrderedJson to_layout_document(const NestResult& r, const Instance& inst, size_t bin = 0);
// The jagua-rs/sparrow solution (ExtSPSolution / ExtBPSolution) naming the instance file; only for
// jagua instances (throws invalid_argument otherwise).
std::string to_jagua_solution(const NestResult& r, const Instance& inst);
// The SVG picture of the layout (all bins side by side in bin order).
void write_svg(const NestResult& r, const std::string& path);

}  // namespace packoracle::nest
