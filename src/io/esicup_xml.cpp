// ESICUP nesting XML reader (issue #8 item 6): a small scanner for the elements the files use
// (<polygon id>, <segment x0 y0 ...>, <nfp>/<ifp> with static/orbiting/resulting polygons). Not a
// general XML parser: no entities, comments or CDATA occur inside these elements.
#include "packoracle/esicup_xml.hpp"

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::esicup {

namespace {

// Attributes of the tag starting at text[pos] ('<'), up to its '>'.
std::map<std::string, std::string> attributes(const std::string& t, size_t pos, size_t& end, const std::string& where) {
  end = t.find('>', pos);
  if (end == std::string::npos) throw Error(ErrorCode::invalid_argument, where + ": unterminated tag");
  std::map<std::string, std::string> out;
  size_t i = t.find_first_of(" \t\r\n", pos);
  while (i != std::string::npos && i < end) {
    const size_t eq = t.find('=', i);
    if (eq == std::string::npos || eq > end) break;
    size_t k0 = t.find_first_not_of(" \t\r\n", i);
    const std::string key = t.substr(k0, t.find_last_not_of(" \t\r\n", eq - 1) + 1 - k0);
    const size_t q0 = t.find('"', eq);
    const size_t q1 = t.find('"', q0 + 1);
    if (q0 == std::string::npos || q1 == std::string::npos || q1 > end)
      throw Error(ErrorCode::invalid_argument, where + ": malformed attribute " + key);
    out[key] = t.substr(q0 + 1, q1 - q0 - 1);
    i = q1 + 1;
  }
  return out;
}

Rational number(const std::string& s, const std::string& where) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  if (a == std::string::npos) throw Error(ErrorCode::bad_number, where + ": empty number");
  return parse_exact(s.substr(a, b - a + 1));
}

const std::string& attr(const std::map<std::string, std::string>& m, const char* key, const std::string& where) {
  auto it = m.find(key);
  if (it == m.end()) throw Error(ErrorCode::invalid_argument, where + ": missing attribute " + key);
  return it->second;
}

void read_pairs(const std::string& t, const char* tag, const std::string& path, std::vector<PairEntry>& out) {
  const std::string open = std::string("<") + tag + ">", close = std::string("</") + tag + ">";
  for (size_t p = t.find(open); p != std::string::npos; p = t.find(open, p + 1)) {
    const size_t q = t.find(close, p);
    if (q == std::string::npos) throw Error(ErrorCode::invalid_argument, path + ": unterminated " + open);
    const std::string where = path + ": " + tag + " #" + std::to_string(out.size());
    PairEntry e;
    auto element = [&](const char* name) {
      const size_t s = t.find(std::string("<") + name, p);
      if (s == std::string::npos || s > q) throw Error(ErrorCode::invalid_argument, where + ": missing " + name);
      size_t end = 0;
      return attributes(t, s, end, where);
    };
    const auto st = element("staticPolygon"), orb = element("orbitingPolygon"), res = element("resultingPolygon");
    e.static_id = attr(st, "idPolygon", where);
    e.static_angle = number(attr(st, "angle", where), where);
    e.static_mirror = st.count("mirror") ? st.at("mirror") : "none";
    e.orbiting_id = attr(orb, "idPolygon", where);
    e.orbiting_angle = number(attr(orb, "angle", where), where);
    e.orbiting_mirror = orb.count("mirror") ? orb.at("mirror") : "none";
    e.result_id = attr(res, "idPolygon", where);
    out.push_back(std::move(e));
  }
}

}  // namespace

XmlDocument read_xml(const std::string& path) {
  const std::string t = read_text_file(path);
  XmlDocument doc;
  if (size_t n = t.find("<name>"); n != std::string::npos) {
    const size_t e = t.find("</name>", n);
    if (e != std::string::npos) doc.name = t.substr(n + 6, e - n - 6);
  }
  for (size_t p = t.find("<polygon "); p != std::string::npos; p = t.find("<polygon ", p + 1)) {
    size_t end = 0;
    const auto a = attributes(t, p, end, path);
    const std::string id = attr(a, "id", path + ": <polygon>");
    const size_t close = t.find("</polygon>", end);
    if (close == std::string::npos) throw Error(ErrorCode::invalid_argument, path + ": unterminated polygon " + id);
    Ring ring;
    for (size_t s = t.find("<segment", end); s != std::string::npos && s < close; s = t.find("<segment", s + 1)) {
      size_t se = 0;
      const auto sa = attributes(t, s, se, path + ": polygon " + id);
      const std::string w = path + ": polygon " + id + " segment";
      ring.push_back({number(attr(sa, "x0", w), w), number(attr(sa, "y0", w), w)});
    }
    doc.polygons[id] = std::move(ring);
    p = close;
  }
  read_pairs(t, "nfp", path, doc.nfps);
  read_pairs(t, "ifp", path, doc.ifps);
  return doc;
}

Polygon posed_polygon(const Ring& r, const Rational& angle, bool bbox_min, const std::string& where) {
  const Rational k = angle / 90;
  if (k.get_den() != 1) throw Error(ErrorCode::invalid_argument, where + ": angle is not a multiple of 90");
  Polygon p = rotated_quarter_turns(make_polygon(r, {}), static_cast<int>(((k.get_num().get_si() % 4) + 4) % 4));
  if (bbox_min) {
    const Box2 b = bounding_box(p);
    p = translated(p, Point2{-b.min.x, -b.min.y});
  }
  return p;
}

}  // namespace packoracle::esicup
