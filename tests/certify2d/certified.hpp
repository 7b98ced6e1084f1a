// A Report together with its JSON document (src/io/certify_json.cpp), for tests that check the
// documented output schema; the typed fields are checked on the Report itself (issue #9).
#pragma once
#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"

namespace packoracle::test {

struct Certified : certify::Report {
  OrderedJson doc;
  Certified(certify::Report r) : certify::Report(std::move(r)), doc(certify::to_json(static_cast<const certify::Report&>(*this))) {}
};

}  // namespace packoracle::test
