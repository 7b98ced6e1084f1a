// Exact JSON reader (issue #2: "nlohmann-json with its number-string callback").
#include "packoracle/json_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"

namespace packoracle {

namespace {

// Builds a DOM like nlohmann's own parser, but float literals are stored as their text.
class ExactSax : public nlohmann::json_sax<Json> {
 public:
  Json root;
  bool null() override { return put(Json(nullptr)); }
  bool boolean(bool v) override { return put(Json(v)); }
  bool number_integer(number_integer_t v) override { return put(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
  bool number_float(number_float_t, const string_t& s) override { return put(Json(s)); }
  bool string(string_t& v) override { return put(Json(std::move(v))); }
  bool binary(binary_t& v) override { return put(Json::binary(v)); }
  bool start_object(std::size_t) override {
    Json* p = place(Json::object());
    stack_.push_back(p);
    return true;
  }
  bool key(string_t& k) override {
    // one map lookup per key: the duplicate test and the slot the value goes into (issue #12 goal B)
    auto r = stack_.back()->get_ref<Json::object_t&>().emplace(std::move(k), nullptr);
    if (!r.second) {
      error_ = "duplicate key '" + r.first->first + "'";
      return false;
    }
    slot_ = &r.first->second;
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    Json* p = place(Json::array());
    stack_.push_back(p);
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
    // 406: a literal beyond the binary64 range (1e400), so |x| > 10^15: the number limit, not syntax.
    too_large_ = ex.id == 406;
    error_ = "at byte " + std::to_string(pos) + ": " + ex.what();
    return false;
  }
  const std::string& error() const { return error_; }
  bool too_large() const { return too_large_; }

 private:
  std::vector<Json*> stack_;
  Json* slot_ = nullptr;  // the value of the key just read
  std::string error_;
  bool too_large_ = false;
  Json* place(Json v) {
    if (stack_.empty()) {
      root = std::move(v);
      return &root;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    *slot_ = std::move(v);
    return slot_;
  }
  bool put(Json v) {
    place(std::move(v));
    return true;
  }
};

}  // namespace

Json parse_json_exact(const std::string& text, const std::string& source_name) {
  ExactSax sax;
  const bool ok = Json::sax_parse(text, &sax, nlohmann::detail::input_format_t::json, true, false);
  if (!ok) {
    const std::string why = sax.error().empty() ? "invalid JSON" : sax.error();
    // nlohmann rejects NaN/Infinity literals as syntax errors: say so plainly.
    throw Error(sax.too_large() ? ErrorCode::number_too_large : ErrorCode::json_syntax, source_name + ": " + why);
  }
  return std::move(sax.root);
}

std::string read_text_file(const std::string& path) {
  // A name JSON cannot echo is refused before use (issue #14 item 6): typed error, exit 3.
  if (!is_valid_utf8(path))
    throw Error(ErrorCode::invalid_argument, "file name '" + path + "' is not valid UTF-8");
  if (path == "-") {  // read in blocks, so an endless stream stops at the size limit
    std::string s;
    char buf[1 << 16];
    while (std::cin.read(buf, sizeof buf) || std::cin.gcount() > 0) {
      s.append(buf, static_cast<size_t>(std::cin.gcount()));
      limits::check_input_size(limits::InputCount::file_bytes, s.size(), "standard input");
    }
    return s;
  }
  // A directory opens as a stream on Linux and reads as nothing: it must not become an empty input
  // (an empty mesh turned a scene into "infeasible"); every read failure is io_error, exit 3.
  // One stat, one open and read() straight into the string (issue #12 goal B: no stream copy).
  struct stat st;
  const bool stat_ok = ::stat(path.c_str(), &st) == 0;
  if (stat_ok && S_ISDIR(st.st_mode)) throw Error(ErrorCode::io_error, "cannot read '" + path + "': it is a directory");
  const bool regular = stat_ok && S_ISREG(st.st_mode);
  if (regular) limits::check_input_size(limits::InputCount::file_bytes, static_cast<std::uint64_t>(st.st_size), path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorCode::io_error, "cannot read '" + path + "'");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  std::string s;
  // a regular file: its size plus one byte, so the final read sees the end without a regrowth
  s.resize(regular ? static_cast<size_t>(st.st_size) + 1 : size_t(1) << 16);
  size_t used = 0;
  for (;;) {
    if (used == s.size()) s.resize(2 * s.size());
    const ssize_t k = ::read(fd, &s[used], s.size() - used);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) throw Error(ErrorCode::io_error, "error reading '" + path + "'");
    if (k == 0) break;
    used += static_cast<size_t>(k);
  }
  s.resize(used);
  return s;
}

bool claim_output(OutputClaimant who) {
  static std::atomic<int> owner{0};  // 0 none, else 1 + OutputClaimant
  int expected = 0;
  const int me = 1 + static_cast<int>(who);
  return owner.compare_exchange_strong(expected, me) || expected == me;
}

void write_text_file(const std::string& path, const std::string& text) {
  // The watchdog already printed "undecided" and is ending the process: print nothing.
  if (!claim_output(OutputClaimant::run))
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  // Every document goes out through here: no input byte reaches a terminal or an XML file raw.
  const std::string shown = escape_for_display(text);
  if (path == "-") {
    std::cout << shown;
    std::cout.flush();
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCode::io_error, "cannot write '" + path + "'");
  out << shown;
  if (!out) throw Error(ErrorCode::io_error, "error writing '" + path + "'");
}

Json read_json_file(const std::string& path) { return parse_json_exact(read_text_file(path), path); }

void check_keys(const Json& v, std::initializer_list<const char*> allowed, const std::string& where) {
  if (!v.is_object()) throw Error(ErrorCode::wrong_type, where + " must be an object");
  for (auto it = v.begin(); it != v.end(); ++it) {
    bool known = false;
    for (const char* k : allowed) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
      throw Error(ErrorCode::unknown_key, where + ": unknown key '" + it.key() + "' (allowed: " + list + ")");
    }
  }
}

const Json& require(const Json& v, const char* key, const std::string& where) {
  if (!v.is_object()) throw Error(ErrorCode::wrong_type, where + " must be an object");
  auto it = v.find(key);
  if (it == v.end()) throw Error(ErrorCode::missing_key, where + ": missing key '" + key + "'");
  return *it;
}

Rational read_number(const Json& v, NumberModel model, const std::string& where) {
  Rational x;
  try {
    if (v.is_number_integer()) {
      x = v.is_number_unsigned() ? parse_exact(std::to_string(v.get<std::uint64_t>()))
                                 : parse_exact(std::to_string(v.get<std::int64_t>()));
    } else if (v.is_string()) {
      x = parse_exact(v.get<std::string>());
    } else {
      throw Error(ErrorCode::wrong_type, "expected a number, got " + std::string(v.type_name()));
    }
  } catch (const Error& e) {
    throw Error(e.code(), where + ": " + e.message(), e.item(), e.vertex());
  }
  return apply_number_model(x, model);
}

Point2 read_point(const Json& v, NumberModel model, const std::string& where) {
  if (!v.is_array() || v.size() != 2) throw Error(ErrorCode::wrong_type, where + " must be [x, y]");
  return {read_number(v[0], model, where + "[0]"), read_number(v[1], model, where + "[1]")};
}

Ring read_ring(const Json& v, NumberModel model, const std::string& where) {
  if (!v.is_array()) throw Error(ErrorCode::wrong_type, where + " must be an array of [x, y]");
  limits::check_input_size(limits::InputCount::shape_vertices, v.size(), where);
  Ring r;
  r.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    try {
      r.push_back(read_point(v[i], model, where + "[" + std::to_string(i) + "]"));
    } catch (const Error& e) {
      throw Error(e.code(), e.message(), e.item(), static_cast<long>(i));
    }
  }
  return r;
}

Polygon read_shape(const Json& v, NumberModel model, std::optional<long> item, const std::string& where) {
  check_keys(v, {"outer", "holes"}, where);
  try {
    Ring outer = read_ring(require(v, "outer", where), model, where + ".outer");
    std::vector<Ring> holes;
    if (v.contains("holes")) {
      const Json& hs = v.at("holes");
      if (!hs.is_array()) throw Error(ErrorCode::wrong_type, where + ".holes must be an array of rings");
      for (size_t h = 0; h < hs.size(); ++h)
        holes.push_back(read_ring(hs[h], model, where + ".holes[" + std::to_string(h) + "]"));
    }
    limits::check_input_size(limits::InputCount::shape_vertices, limits::shape_vertex_count(outer, holes), where);
    return make_polygon(std::move(outer), std::move(holes), item);
  } catch (const Error& e) {
    if (item && !e.item()) throw e.with_item(*item);
    throw;
  }
}

OrderedJson to_json(const Rational& x) { return to_string(x); }
void put_exact(OrderedJson& o, const std::string& key, const Rational& x) {
  o[key] = to_string(x);
  o[key + "_double"] = to_double(x);
}
OrderedJson to_json(const Point2& p) { return OrderedJson::array({to_string(p.x), to_string(p.y)}); }
OrderedJson to_json(const Ring& r) {
  OrderedJson a = OrderedJson::array();
  for (const Point2& p : r) a.push_back(to_json(p));
  return a;
}
OrderedJson to_json(const Polygon& p) {
  OrderedJson o = OrderedJson::object();
  o["outer"] = to_json(p.outer);
  OrderedJson hs = OrderedJson::array();
  for (const Ring& h : p.holes) hs.push_back(to_json(h));
  o["holes"] = std::move(hs);
  return o;
}

// Invalid UTF-8 cannot reach here from input (the parser and read_text_file reject it, Error
// escapes it); `replace` makes a missed path print U+FFFD instead of throwing (issue #14 item 6).
std::string dump(const OrderedJson& doc) {
  return doc.dump(2, ' ', false, OrderedJson::error_handler_t::replace) + "\n";
}

}  // namespace packoracle

namespace packoracle {
OrderedJson to_json(const Region& r) {
  OrderedJson o = OrderedJson::object();
  OrderedJson faces = OrderedJson::array(), edges = OrderedJson::array(), points = OrderedJson::array();
  for (const Polygon& f : r.faces) faces.push_back(to_json(f));
  for (const Segment2& s : r.edges) edges.push_back(OrderedJson::array({to_json(s.a), to_json(s.b)}));
  for (const Point2& p : r.points) points.push_back(to_json(p));
  o["faces"] = std::move(faces);
  o["edges"] = std::move(edges);
  o["points"] = std::move(points);
  return o;
}
}  // namespace packoracle
