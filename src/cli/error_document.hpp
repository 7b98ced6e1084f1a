// The typed error document {"error": {"code", "message", "item", "vertex"}} exactly as the CLI
// prints it (docs/formats.md "Error document"): the one builder, used by main.cpp, certify --batch,
// serve and merge.
#pragma once
#include <string>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::cli {

inline OrderedJson error_body(const Error& e) {
  OrderedJson err = OrderedJson::object();
  err["code"] = to_string(e.code());
  err["message"] = e.message();
  err["item"] = e.item() ? OrderedJson(*e.item()) : OrderedJson(nullptr);
  err["vertex"] = e.vertex() ? OrderedJson(*e.vertex()) : OrderedJson(nullptr);
  return err;
}

// The bytes the CLI writes to stdout for an uncaught Error (dump(): indented, trailing newline).
inline std::string error_document_text(const Error& e) {
  OrderedJson doc = OrderedJson::object();
  doc["error"] = error_body(e);
  return dump(doc);
}

// The line the CLI writes to stderr for the same error.
inline std::string error_stderr_text(const Error& e) { return "packoracle: error: " + escape_for_display(e.what()) + "\n"; }

}  // namespace packoracle::cli
