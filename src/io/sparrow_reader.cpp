// Direct reader for sparrow strip-packing solutions (issue #12 goal B; contract in sparrow_reader.hpp).
// A strict JSON scanner over the file text (RFC 8259 grammar, as nlohmann's strict parse) that
// gives up (Defer) on everything outside its subset: then the DOM reader decides.
#include "src/io/sparrow_reader.hpp"

#include <string_view>
#include <utility>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"
#include "packoracle/json_io.hpp"
#include "src/core/number_fast.hpp"

namespace packoracle::certify::detail {

namespace {

struct Defer {};  // outside the subset, or invalid: the DOM reader decides
[[noreturn]] void give_up() { throw Defer{}; }

struct Num {
  std::string_view text;
  bool integer;  // no fraction, no exponent
};

// |value| < 10^308 (certainly finite in binary64; nlohmann rejects an infinite literal), from the
// digits: the decimal magnitude is (integer digits, or minus the fraction's leading zeros) + exponent.
bool certainly_finite(std::string_view t) {
  size_t i = t[0] == '-' ? 1 : 0;
  long mag = 0;  // 10^(mag-1) ≤ |v| < 10^mag for nonzero v
  bool nonzero = false;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
    if (nonzero || t[i] != '0') nonzero = true, ++mag;
  }
  if (i < t.size() && t[i] == '.') {
    for (++i; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) {
      if (nonzero) continue;
      if (t[i] == '0') --mag;
      else nonzero = true;
    }
  }
  if (!nonzero) return true;
  long e = 0;
  if (i < t.size()) {  // exponent
    ++i;
    bool neg = false;
    if (t[i] == '+' || t[i] == '-') neg = t[i] == '-', ++i;
    for (; i < t.size(); ++i)
      if (e < 100000) e = e * 10 + (t[i] - '0');
    if (neg) e = -e;
  }
  return mag + e <= 308;
}

class Scan {
 public:
  explicit Scan(std::string_view s) : s_(s) {}

  char peek() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) give_up();
    ++i_;
  }
  bool eat(char c) {
    if (peek() != c) return false;
    ++i_;
    return true;
  }
  void end() {
    if (peek() != '\0' || i_ != s_.size()) give_up();
  }
  bool null_next() { return peek() == 'n'; }

  // An ASCII string without escapes or control characters.
  std::string_view string() {
    expect('"');
    const size_t b = i_;
    for (; i_ < s_.size() && s_[i_] != '"'; ++i_) {
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c < 0x20 || c >= 0x80 || c == '\\') give_up();
    }
    if (i_ == s_.size()) give_up();
    return s_.substr(b, i_++ - b);
  }

  Num number() {
    peek();
    const size_t b = i_;
    bool integer = true;
    if (at('-')) ++i_;
    if (at('0')) ++i_;
    else if (digit()) digits();
    else give_up();
    if (at('.')) {
      ++i_, integer = false;
      if (!digit()) give_up();
      digits();
    }
    if (at('e') || at('E')) {
      ++i_, integer = false;
      if (at('+') || at('-')) ++i_;
      if (!digit()) give_up();
      digits();
    }
    const Num n{s_.substr(b, i_ - b), integer};
    if (!certainly_finite(n.text)) give_up();
    return n;
  }

  // { "key": value, ... }: on_key(key) reads the value. Duplicate keys (the DOM reader's error)
  // and objects of more than kKeys keys give up.
  template <class F>
  void object(F&& on_key) {
    constexpr size_t kKeys = 16;
    std::string_view keys[kKeys];
    size_t n = 0;
    expect('{');
    if (eat('}')) return;
    for (;;) {
      const std::string_view k = string();
      for (size_t j = 0; j < n; ++j)
        if (keys[j] == k) give_up();
      if (n == kKeys) give_up();
      keys[n++] = k;
      expect(':');
      on_key(k);
      if (eat(',')) continue;
      expect('}');
      return;
    }
  }
  template <class F>
  void array(F&& on_element) {
    expect('[');
    if (eat(']')) return;
    for (;;) {
      on_element();
      if (eat(',')) continue;
      expect(']');
      return;
    }
  }

  void skip(int depth = 0) {
    if (depth > 200) give_up();
    switch (peek()) {
      case '{': object([&](std::string_view) { skip(depth + 1); }); return;
      case '[': array([&] { skip(depth + 1); }); return;
      case '"': string(); return;
      case 't': word("true"); return;
      case 'f': word("false"); return;
      case 'n': word("null"); return;
      default: number();
    }
  }

 private:
  std::string_view s_;
  size_t i_ = 0;
  bool at(char c) const { return i_ < s_.size() && s_[i_] == c; }
  bool digit() const { return i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9'; }
  void digits() {
    while (digit()) ++i_;
  }
  void word(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) give_up();
    i_ += w.size();
  }
};

// read_number on the DOM value of this literal: an integer literal went through its int64 /
// uint64 value (the same text except "-0"), any other literal through its text. Written into
// `out` (no allocation for short literals, src/core/number_fast.hpp).
void number_into(const Num& n, NumberModel m, Rational& out, Rational& scratch) {
  packoracle::detail::read_exact_into(n.text == "-0" ? std::string_view("0") : n.text, m, out, scratch);
}
Rational number_value(const Num& n, NumberModel m) {
  Rational out, scratch;
  number_into(n, m, out, scratch);
  return out;
}
Rational read_num(Scan& s, NumberModel m) { return number_value(s.number(), m); }


// read_long: an integer literal; only those that fit 18 digits (longer ones: the DOM reader).
long read_int(Scan& s) {
  const Num n = s.number();
  const size_t sign = n.text[0] == '-' ? 1 : 0;
  if (!n.integer || n.text.size() - sign > 18) give_up();
  long v = 0;
  for (size_t i = sign; i < n.text.size(); ++i) v = v * 10 + (n.text[i] - '0');
  return sign ? -v : v;
}

// number_text of a claim value, or nothing (not a string or number).
std::optional<std::string> claim_text(Scan& s) {
  const char c = s.peek();
  if (c == '"') return std::string(s.string());
  if (c == '-' || (c >= '0' && c <= '9')) {
    const Num n = s.number();
    if (!n.integer) return std::string(n.text);
    if (n.text.size() > 18) give_up();
    return n.text == "-0" ? std::string("0") : std::string(n.text);  // = std::to_string of its value
  }
  s.skip();
  return std::nullopt;
}

// Rational's move is not noexcept (mpq_init), so a growing vector of points copies them: the
// literals are collected first, then converted into a vector of the right size.
Ring read_ring(Scan& s, NumberModel m) {
  const std::uint64_t limit = limits::input_limits().shape_vertices;
  std::vector<std::pair<Num, Num>> lit;
  s.array([&] {
    if (lit.size() >= limit) give_up();
    s.expect('[');
    const Num x = s.number();
    s.expect(',');
    const Num y = s.number();
    s.expect(']');
    lit.emplace_back(x, y);
  });
  Ring r(lit.size());
  Rational scratch;
  for (size_t i = 0; i < lit.size(); ++i) {
    number_into(lit[i].first, m, r[i].x, scratch);
    number_into(lit[i].second, m, r[i].y, scratch);
  }
  return r;
}

// {"type": "simple_polygon", "data": [[x, y], ...]} ("type" first).
Polygon read_shape(Scan& s, NumberModel m, long id) {
  bool typed = false, have = false;
  Polygon p;
  s.object([&](std::string_view k) {
    if (k == "type") {
      if (s.string() != "simple_polygon") give_up();
      typed = true;
    } else if (k == "data") {
      if (!typed) give_up();
      p = make_polygon(read_ring(s, m), {}, id);
      have = true;
    } else {
      s.skip();
    }
  });
  if (!have) give_up();
  return p;
}

ItemType read_item(Scan& s, NumberModel m, long& id) {
  ItemType t;
  bool has_id = false, has_demand = false, has_shape = false;
  s.object([&](std::string_view k) {
    if (k == "id") {
      id = read_int(s), has_id = true;
    } else if (k == "demand") {
      t.demand = read_int(s), has_demand = true;
      if (t.demand < 0) give_up();
    } else if (k == "shape") {
      if (!has_id) give_up();  // make_polygon names the item
      t.shape = read_shape(s, m, id), has_shape = true;
    } else if (k == "allowed_orientations") {
      if (s.null_next()) return s.skip();
      std::vector<Rational> o;
      s.array([&] { o.push_back(floor_mod(read_num(s, m), 360)); });
      if (o.empty()) o.push_back(0);  // [] = no rotation (ESICUP README §4.1)
      t.orientations = std::move(o);
    } else if (k == "min_quality") {
      if (s.null_next()) return s.skip();
      t.min_quality = read_int(s);
    } else {
      s.skip();
    }
  });
  if (!has_id || !has_demand || !has_shape) give_up();
  t.id = std::to_string(id);
  return t;
}

struct SolutionPart {
  std::optional<std::string_view> instance;
  std::optional<Rational> strip_width;
  std::vector<Placement> placements;
  std::vector<long> item_ids;
  bool has_layout = false, root_density = false;
  std::optional<std::string> root_claim, layout_claim;
};

// Literals first, then the placements (see read_ring: a growing vector would copy them).
void read_placements(Scan& s, NumberModel m, SolutionPart& out) {
  struct Lit {
    Num rotation, x, y;
  };
  std::vector<Lit> lit;
  s.array([&] {
    Lit l{};
    long id = 0;
    bool has_id = false, has_tr = false;
    s.object([&](std::string_view k) {
      if (k == "item_id") {
        id = read_int(s), has_id = true;
      } else if (k == "transformation") {
        bool rot = false, tr = false;
        s.object([&](std::string_view q) {
          if (q == "rotation") {
            l.rotation = s.number(), rot = true;
          } else if (q == "translation") {
            s.expect('[');
            l.x = s.number();
            s.expect(',');
            l.y = s.number();
            s.expect(']');
            tr = true;
          } else {
            s.skip();
          }
        });
        if (!rot || !tr) give_up();
        has_tr = true;
      } else {
        s.skip();
      }
    });
    if (!has_id || !has_tr) give_up();
    out.item_ids.push_back(id);
    lit.push_back(l);
  });
  out.placements.resize(lit.size());
  Rational scratch;
  for (size_t k = 0; k < lit.size(); ++k) {
    Placement& pl = out.placements[k];
    number_into(lit[k].rotation, m, pl.rotation_deg, scratch);
    number_into(lit[k].x, m, pl.translation.x, scratch);
    number_into(lit[k].y, m, pl.translation.y, scratch);
  }
}

SolutionPart read_solution(std::string_view text, NumberModel m) {
  Scan s(text);
  SolutionPart out;
  s.object([&](std::string_view k) {
    if (k == "instance") {
      if (s.peek() != '"') give_up();
      out.instance = s.string();
    } else if (k == "strip_width") {
      out.strip_width = read_num(s, m);
    } else if (k == "density") {
      out.root_density = true;
      out.root_claim = claim_text(s);
    } else if (k == "layout") {
      out.has_layout = true;
      bool placed = false;
      s.object([&](std::string_view q) {
        if (q == "placed_items") read_placements(s, m, out), placed = true;
        else if (q == "density") out.layout_claim = claim_text(s);
        else s.skip();
      });
      if (!placed) give_up();
    } else if (k == "items" || k == "solution" || k == "layouts" || k == "packoracle_layout" || k == "claimed_layouts") {
      give_up();  // another format or a combined document: the DOM reader
    } else {
      s.skip();
    }
  });
  s.end();
  if (!out.has_layout || !out.strip_width) give_up();
  return out;
}

void read_instance(std::string_view text, NumberModel m, Layout& L) {
  Scan s(text);
  std::vector<std::pair<long, ItemType>> items;
  bool has_items = false;
  s.object([&](std::string_view k) {
    if (k == "items") {
      has_items = true;
      s.array([&] {
        long id = -1;
        ItemType t = read_item(s, m, id);
        items.emplace_back(id, std::move(t));
      });
    } else if (k == "strip_height") {
      L.strip_height = read_num(s, m);
    } else {
      s.skip();
    }
  });
  s.end();
  if (!has_items || !L.strip_height) give_up();
  // ids 0..n-1 without repeats (the DOM reader's check)
  L.items.resize(items.size());
  std::vector<bool> seen(items.size(), false);
  for (auto& [id, t] : items) {
    if (id < 0 || id >= static_cast<long>(items.size()) || seen[id]) give_up();
    seen[id] = true;
    L.items[id] = std::move(t);
  }
}

}  // namespace

std::optional<Layout> read_sparrow_direct(const ReadRequest& rq, const std::string& solution_text) {
  if (rq.layout_name || (rq.format != InputFormat::automatic && rq.format != InputFormat::jagua)) return std::nullopt;
  try {
    const NumberModel m = rq.numbers;
    SolutionPart sol = read_solution(solution_text, m);
    Layout L;
    L.name = stem_of(rq.layout_path);
    if (rq.instance_path) L.instance_path = *rq.instance_path;
    else if (sol.instance) L.instance_path = resolve_instance(rq.layout_path, std::string(*sol.instance));
    else give_up();
    read_instance(read_text_file(L.instance_path), m, L);
    L.format = "jagua-spp";
    L.kind = LayoutKind::strip;
    L.strip_width = std::move(sol.strip_width);
    L.containers.push_back(rectangle_container(*L.strip_width, *L.strip_height, "strip"));
    for (size_t k = 0; k < sol.placements.size(); ++k) {
      const long id = sol.item_ids[k];
      if (id < 0 || id >= static_cast<long>(L.items.size())) give_up();
      sol.placements[k].item = static_cast<size_t>(id);
      sol.placements[k].container = 0;
    }
    L.placements = std::move(sol.placements);
    const std::optional<std::string>& claim = sol.root_density ? sol.root_claim : sol.layout_claim;
    if (claim) L.claims.push_back({"density", *claim, sol.root_density ? "solution.density" : "solution.layout.density"});
    check_layout_size(L, rq.layout_path);
    return L;
  } catch (const Defer&) {
    return std::nullopt;
  } catch (const Error&) {  // every error is raised again, with its location, by the DOM reader
    return std::nullopt;
  }
}

}  // namespace packoracle::certify::detail
