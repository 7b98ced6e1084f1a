// Exact mesh readers/writers (issue #4, "Meshes"): OBJ, PLY (ASCII), OFF, STL (ASCII).
// Every coordinate is parsed from its TEXT by parse_exact, then the number model is applied.
// Errors are Error(mesh_syntax | io_error | bad_number | number_too_large) naming "FILE:LINE".
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "packoracle/error.hpp"
#include "packoracle/input_limits.hpp"
#include "packoracle/text_io.hpp"
#include "packoracle/mesh.hpp"

namespace packoracle {
namespace {

struct Reader {
  std::string source;
  NumberModel model;
  long line = 0;
  long byte = -1;  // in a binary body, errors name the byte offset instead of the line

  std::string where() const { return source + (byte >= 0 ? ": byte " + std::to_string(byte) : ":" + std::to_string(line)); }
  [[noreturn]] void fail(const std::string& what) const { throw Error(ErrorCode::mesh_syntax, where() + ": " + what); }
  Rational number(const std::string& tok) const {
    try {
      return apply_number_model(parse_exact(tok), model);
    } catch (const Error& e) {
      throw Error(e.code(), where() + ": " + e.message());
    }
  }
  long integer(const std::string& tok, const char* what) const {
    if (tok.empty() || tok.size() > 12) fail(std::string("bad ") + what + " '" + tok + "'");
    size_t k = (tok[0] == '-' || tok[0] == '+') ? 1 : 0;
    if (k == tok.size()) fail(std::string("bad ") + what + " '" + tok + "'");
    for (size_t i = k; i < tok.size(); ++i)
      if (!std::isdigit(static_cast<unsigned char>(tok[i]))) fail(std::string("bad ") + what + " '" + tok + "'");
    return std::stol(tok);
  }
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0, n = s.size();
  while (i < n) {
    while (i < n && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < n && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// Splits text into lines (handles \n and \r\n).
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n') {
      size_t end = i;
      if (end > start && text[end - 1] == '\r') --end;
      out.push_back(text.substr(start, end - start));
      start = i + 1;
    }
  }
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rational dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Adds polygon `idx` to m: triangles directly; larger polygons fan-triangulated only if they are
// exactly planar and strictly convex (otherwise the fan could change the surface: mesh_syntax).
void add_polygon(const Reader& rd, Mesh& m, const std::vector<long>& idx) {
  if (idx.size() < 3) rd.fail("a face needs at least 3 vertices");
  for (long i : idx)
    if (i < 0 || static_cast<size_t>(i) >= m.vertices.size())
      rd.fail("vertex index " + std::to_string(i + 1) + " out of range (1.." + std::to_string(m.vertices.size()) + ")");
  if (idx.size() == 3) {
    m.faces.push_back({static_cast<std::uint32_t>(idx[0]), static_cast<std::uint32_t>(idx[1]),
                       static_cast<std::uint32_t>(idx[2])});
    return;
  }
  const size_t n = idx.size();
  Point3 normal{0, 0, 0};  // Newell normal, exact
  for (size_t i = 0; i < n; ++i) {
    const Point3 c = cross(m.vertices[idx[i]], m.vertices[idx[(i + 1) % n]]);
    normal = {normal.x + c.x, normal.y + c.y, normal.z + c.z};
  }
  const Point3& p0 = m.vertices[idx[0]];
  if (sgn(dot(normal, normal)) == 0) rd.fail("degenerate polygon with " + std::to_string(n) + " vertices");
  for (size_t i = 1; i < n; ++i)
    if (sgn(dot(normal, sub(m.vertices[idx[i]], p0))) != 0)
      rd.fail("non-planar polygon with " + std::to_string(n) + " vertices (exact test); triangulate it first");
  for (size_t i = 0; i < n; ++i) {
    const Point3& a = m.vertices[idx[i]];
    const Point3& b = m.vertices[idx[(i + 1) % n]];
    for (size_t k = 0; k < n; ++k) {
      if (k == i || k == (i + 1) % n) continue;
      if (sgn(dot(normal, cross(sub(b, a), sub(m.vertices[idx[k]], a)))) <= 0)
        rd.fail("polygon with " + std::to_string(n) + " vertices is not strictly convex; triangulate it first");
    }
  }
  for (size_t i = 1; i + 1 < n; ++i)
    m.faces.push_back({static_cast<std::uint32_t>(idx[0]), static_cast<std::uint32_t>(idx[i]),
                       static_cast<std::uint32_t>(idx[i + 1])});
}

// Input size limits (issue #13) on the built mesh. While reading, the file size limit bounds it (rows
// are read from bytes the file holds; a count the file cannot hold stays mesh_syntax).
Mesh check_mesh_size(Mesh m, const std::string& where) {
  limits::check_input_size(limits::InputCount::mesh_vertices, m.vertices.size(), where);
  limits::check_input_size(limits::InputCount::mesh_faces, m.faces.size(), where);
  return m;
}

Mesh read_obj(const std::string& text, Reader& rd) {
  Mesh m;
  long normals = 0, texcoords = 0;
  for (const std::string& raw : lines_of(text)) {
    ++rd.line;
    std::string s = raw;
    if (auto h = s.find('#'); h != std::string::npos) s.resize(h);
    const auto t = split(s);
    if (t.empty()) continue;
    const std::string& k = t[0];
    if (k == "v") {
      // x y z, optionally w (must be exactly 1) or r g b colours (ignored)
      if (t.size() != 4 && t.size() != 5 && t.size() != 7 && t.size() != 8)
        rd.fail("'v' needs x y z (optionally w, or r g b)");
      if (t.size() == 5 && rd.number(t[4]) != 1) rd.fail("'v' with a weight w != 1 is not supported");
      m.vertices.push_back({rd.number(t[1]), rd.number(t[2]), rd.number(t[3])});
    } else if (k == "vn") {
      ++normals;
    } else if (k == "vt") {
      ++texcoords;
    } else if (k == "f") {
      std::vector<long> idx;
      for (size_t i = 1; i < t.size(); ++i) {
        const std::string& tok = t[i];
        const auto slash = tok.find('/');
        const std::string vi = tok.substr(0, slash);
        // the vt / vn parts must be integers (or empty) when present
        if (slash != std::string::npos) {
          std::string rest = tok.substr(slash + 1);
          const auto slash2 = rest.find('/');
          const std::string a = rest.substr(0, slash2), b = slash2 == std::string::npos ? "" : rest.substr(slash2 + 1);
          if (!a.empty()) {
            const long ti = rd.integer(a, "texture index");
            if (ti == 0 || std::labs(ti) > texcoords) rd.fail("texture index " + a + " out of range");
          }
          if (slash2 != std::string::npos) {
            if (b.empty()) rd.fail("empty normal index in '" + tok + "'");
            const long ni = rd.integer(b, "normal index");
            if (ni == 0 || std::labs(ni) > normals) rd.fail("normal index " + b + " out of range");
          }
        }
        long v = rd.integer(vi, "vertex index");
        if (v == 0) rd.fail("vertex index 0 (OBJ indices start at 1)");
        v = v > 0 ? v - 1 : static_cast<long>(m.vertices.size()) + v;  // negative = relative
        idx.push_back(v);
      }
      add_polygon(rd, m, idx);
    } else if (k == "g" || k == "o" || k == "s" || k == "mtllib" || k == "usemtl" || k == "vp") {
      // groups, objects, smoothing, materials: no geometry
    } else {
      rd.fail("unsupported OBJ statement '" + k + "'");
    }
  }
  return m;
}

// Token stream over lines, skipping comments, for OFF and PLY bodies.
struct Tokens {
  std::vector<std::string> lines;
  size_t next_line = 0;
  Reader& rd;
  Tokens(const std::string& text, Reader& r) : lines(lines_of(text)), rd(r) {}
  // next non-empty line's tokens (comments '#' removed); empty at end
  std::vector<std::string> line_tokens(bool strip_comments = true) {
    while (next_line < lines.size()) {
      std::string s = lines[next_line++];
      rd.line = static_cast<long>(next_line);
      if (strip_comments)
        if (auto h = s.find('#'); h != std::string::npos) s.resize(h);
      auto t = split(s);
      if (!t.empty()) return t;
    }
    rd.line = static_cast<long>(lines.size());
    return {};
  }
};

Mesh read_off(const std::string& text, Reader& rd) {
  Tokens tk(text, rd);
  auto t = tk.line_tokens();
  if (t.empty() || t[0] != "OFF") rd.fail("OFF file must start with 'OFF'");
  t.erase(t.begin());
  if (t.empty()) t = tk.line_tokens();
  if (t.size() < 2) rd.fail("expected 'nvertices nfaces nedges'");
  const long nv = rd.integer(t[0], "vertex count"), nf = rd.integer(t[1], "face count");
  if (nv < 0 || nf < 0) rd.fail("negative count");
  Mesh m;
  for (long i = 0; i < nv; ++i) {
    t = tk.line_tokens();
    if (t.empty()) rd.fail("unexpected end of file: " + std::to_string(nv) + " vertices announced");
    if (t.size() != 3 && t.size() != 6 && t.size() != 7) rd.fail("a vertex line needs x y z (optionally a colour)");
    m.vertices.push_back({rd.number(t[0]), rd.number(t[1]), rd.number(t[2])});
  }
  for (long f = 0; f < nf; ++f) {
    t = tk.line_tokens();
    if (t.empty()) rd.fail("unexpected end of file: " + std::to_string(nf) + " faces announced");
    const long n = rd.integer(t[0], "polygon size");
    if (n < 3 || static_cast<size_t>(n) + 1 > t.size()) rd.fail("bad face line");
    const size_t extra = t.size() - 1 - static_cast<size_t>(n);
    if (extra != 0 && extra != 3 && extra != 4) rd.fail("bad face line (trailing values)");
    std::vector<long> idx;
    for (long i = 1; i <= n; ++i) idx.push_back(rd.integer(t[i], "vertex index"));
    add_polygon(rd, m, idx);
  }
  if (!tk.line_tokens().empty()) rd.fail("trailing data after the announced faces");
  return m;
}

// --- binary input (issue #14): little/big-endian PLY and binary STL --------------------------

// Byte cursor over a binary body; every read is bounds-checked (truncation -> mesh_syntax).
struct Bytes {
  const std::string& data;
  std::size_t pos;
  bool big_endian;
  Reader& rd;
  [[noreturn]] void fail(const std::string& what) const {
    rd.byte = static_cast<long>(pos);
    rd.fail(what);
  }
  std::size_t remaining() const { return data.size() - pos; }
  // n ≤ 8 bytes as an unsigned integer in the file's byte order
  std::uint64_t raw(int n, const char* what) {
    if (remaining() < static_cast<std::size_t>(n)) fail(std::string("unexpected end of file reading ") + what);
    std::uint64_t v = 0;
    for (int k = 0; k < n; ++k) {
      const std::uint64_t b = static_cast<unsigned char>(data[pos + (big_endian ? k : n - 1 - k)]);
      v = (v << 8) | b;
    }
    pos += static_cast<std::size_t>(n);
    return v;
  }
};

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool ply_type(const std::string& t, PlyType& out) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::i8},   {"int8", PlyType::i8},     {"uchar", PlyType::u8},    {"uint8", PlyType::u8},
      {"short", PlyType::i16}, {"int16", PlyType::i16},   {"ushort", PlyType::u16},  {"uint16", PlyType::u16},
      {"int", PlyType::i32},   {"int32", PlyType::i32},   {"uint", PlyType::u32},    {"uint32", PlyType::u32},
      {"float", PlyType::f32}, {"float32", PlyType::f32}, {"double", PlyType::f64},  {"float64", PlyType::f64}};
  for (const auto& [n, ty] : names)
    if (t == n) return out = ty, true;
  return false;
}
int ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}
bool ply_is_float(PlyType t) { return t == PlyType::f32 || t == PlyType::f64; }

// The exact value of a finite binary32/binary64 number, then the number model (issue #14).
Rational exact_float(double d, const Bytes& b) {
  if (!std::isfinite(d)) b.fail("non-finite coordinate");
  Rational x(d);  // mpq_set_d: exact for every finite double (and so for every float)
  try {
    check_number_limits(x, std::to_string(d));
    return apply_number_model(x, b.rd.model);
  } catch (const Error& e) {
    b.rd.byte = static_cast<long>(b.pos);
    throw Error(e.code(), b.rd.where() + ": " + e.message());
  }
}

// One binary PLY value: integers exactly; floats exactly (binary32 widened to double exactly).
Rational ply_value(Bytes& b, PlyType t) {
  const std::uint64_t v = b.raw(ply_size(t), "a PLY value");
  switch (t) {
    case PlyType::i8: return Rational(static_cast<long>(static_cast<std::int8_t>(v)));
    case PlyType::u8: return Rational(static_cast<unsigned long>(v));
    case PlyType::i16: return Rational(static_cast<long>(static_cast<std::int16_t>(v)));
    case PlyType::u16: return Rational(static_cast<unsigned long>(v));
    case PlyType::i32: return Rational(static_cast<long>(static_cast<std::int32_t>(v)));
    case PlyType::u32: return Rational(static_cast<unsigned long>(v));
    case PlyType::f32: {
      float f;
      const std::uint32_t u = static_cast<std::uint32_t>(v);
      std::memcpy(&f, &u, 4);
      return exact_float(static_cast<double>(f), b);
    }
    case PlyType::f64: {
      double d;
      std::memcpy(&d, &v, 8);
      return exact_float(d, b);
    }
  }
  return Rational(0);
}
long ply_integer(Bytes& b, PlyType t, const char* what) {
  if (ply_is_float(t)) b.fail(std::string(what) + " has a floating-point type");
  const Rational x = ply_value(b, t);
  return x.get_num().get_si();  // ≤ 32 bits, fits
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType type = PlyType::f32, count_type = PlyType::u8;
};
struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> props;
};

Mesh read_ply(const std::string& text, Reader& rd) {
  // Header: text lines up to "end_header"; the body starts right after its line break.
  enum class Fmt { none, ascii, le, be } fmt = Fmt::none;
  std::vector<PlyElement> elements;
  std::size_t pos = 0;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const std::size_t next = eol == std::string::npos ? text.size() : eol + 1;
    std::string line = text.substr(pos, (eol == std::string::npos ? text.size() : eol) - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = next;
    ++rd.line;
    const auto t = split(line);
    if (rd.line == 1) {
      if (t.size() != 1 || t[0] != "ply") rd.fail("PLY file must start with 'ply'");
      continue;
    }
    if (t.empty()) continue;
    if (t[0] == "end_header") {
      ended = true;
      break;
    }
    if (t[0] == "format") {
      if (t.size() < 2) rd.fail("bad format line");
      if (t[1] == "ascii") fmt = Fmt::ascii;
      else if (t[1] == "binary_little_endian") fmt = Fmt::le;
      else if (t[1] == "binary_big_endian") fmt = Fmt::be;
      else rd.fail("unknown PLY format '" + t[1] + "'");
    } else if (t[0] == "comment" || t[0] == "obj_info") {
    } else if (t[0] == "element") {
      if (t.size() != 3) rd.fail("bad element line");
      elements.push_back({t[1], rd.integer(t[2], "element count"), {}});
      if (elements.back().count < 0) rd.fail("negative element count");
    } else if (t[0] == "property") {
      if (elements.empty()) rd.fail("property before element");
      PlyProperty pr;
      if (t.size() == 5 && t[1] == "list") {
        pr.is_list = true, pr.name = t[4];
        if (!ply_type(t[2], pr.count_type) || !ply_type(t[3], pr.type)) rd.fail("unknown PLY property type");
        if (ply_is_float(pr.count_type)) rd.fail("a list count must have an integer type");
      } else if (t.size() == 3) {
        pr.name = t[2];
        if (!ply_type(t[1], pr.type)) rd.fail("unknown PLY property type '" + t[1] + "'");
      } else {
        rd.fail("bad property line");
      }
      elements.back().props.push_back(pr);
    } else {
      rd.fail("unknown PLY header line '" + t[0] + "'");
    }
  }
  if (!ended) rd.fail("PLY header without end_header");
  if (fmt == Fmt::none) rd.fail("PLY format line missing");
  Mesh m;
  bool have_vertices = false;
  const long header_lines = rd.line;
  Tokens tk(text.substr(pos), rd);  // ASCII body only
  Bytes bytes{text, pos, fmt == Fmt::be, rd};
  for (const PlyElement& e : elements) {
    int xi = -1, yi = -1, zi = -1, li = -1;
    for (size_t p = 0; p < e.props.size(); ++p) {
      if (!e.props[p].is_list) {
        if (e.props[p].name == "x") xi = static_cast<int>(p);
        if (e.props[p].name == "y") yi = static_cast<int>(p);
        if (e.props[p].name == "z") zi = static_cast<int>(p);
      } else if (e.props[p].name == "vertex_indices" || e.props[p].name == "vertex_index") {
        li = static_cast<int>(p);
      }
    }
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if (is_vertex && (xi < 0 || yi < 0 || zi < 0)) rd.fail("vertex element without x, y, z");
    if (is_face && li < 0) rd.fail("face element without vertex_indices");
    if (is_face && !have_vertices) rd.fail("face element before vertex element");
    if (is_face && ply_is_float(e.props[li].type)) rd.fail("vertex_indices must have an integer type");
    if (fmt != Fmt::ascii) {  // every row takes at least min_row bytes: reject counts the file cannot hold
      std::uint64_t min_row = 0;
      for (const PlyProperty& pr : e.props) min_row += static_cast<std::uint64_t>(ply_size(pr.is_list ? pr.count_type : pr.type));
      if (e.count > 0 && (min_row == 0 || static_cast<std::uint64_t>(e.count) > bytes.remaining() / min_row))
        bytes.fail("element '" + e.name + "' announces " + std::to_string(e.count) + " rows, more than the file holds");
    }
    for (long r = 0; r < e.count; ++r) {
      std::vector<Rational> scalars(e.props.size());
      std::vector<long> list;
      if (fmt != Fmt::ascii) {
        for (size_t p = 0; p < e.props.size(); ++p) {
          const PlyProperty& pr = e.props[p];
          if (!pr.is_list) {
            scalars[p] = ply_value(bytes, pr.type);
            continue;
          }
          const long n = ply_integer(bytes, pr.count_type, "list count");
          if (n < 0 || static_cast<std::uint64_t>(n) * ply_size(pr.type) > bytes.remaining())
            bytes.fail("list of " + std::to_string(n) + " values does not fit in the file");
          for (long k = 0; k < n; ++k) {
            if (static_cast<int>(p) == li) list.push_back(ply_integer(bytes, pr.type, "vertex index"));
            else ply_value(bytes, pr.type);
          }
        }
      } else {
        auto t = tk.line_tokens(false);
        rd.line += header_lines;
        if (t.empty()) rd.fail("unexpected end of file in element '" + e.name + "'");
        size_t q = 0;
        std::vector<std::string> words(e.props.size());
        for (size_t p = 0; p < e.props.size(); ++p) {
          if (q >= t.size()) rd.fail("too few values in element '" + e.name + "'");
          if (e.props[p].is_list) {
            const long n = rd.integer(t[q++], "list size");
            if (n < 0 || q + static_cast<size_t>(n) > t.size()) rd.fail("bad list");
            for (long k = 0; k < n; ++k) {
              if (static_cast<int>(p) == li) list.push_back(rd.integer(t[q], "vertex index"));
              ++q;
            }
          } else {
            words[p] = t[q++];
          }
        }
        if (q != t.size()) rd.fail("too many values in element '" + e.name + "'");
        if (is_vertex) {
          scalars[xi] = rd.number(words[xi]), scalars[yi] = rd.number(words[yi]), scalars[zi] = rd.number(words[zi]);
        }
      }
      if (is_vertex && fmt != Fmt::ascii)  // integer-typed coordinates get the number model too
        for (int c : {xi, yi, zi})
          if (!ply_is_float(e.props[c].type)) scalars[c] = apply_number_model(scalars[c], rd.model);
      if (is_vertex) m.vertices.push_back({scalars[xi], scalars[yi], scalars[zi]});
      if (is_face) {
        if (fmt != Fmt::ascii) rd.byte = static_cast<long>(bytes.pos);
        add_polygon(rd, m, list);
      }
    }
    have_vertices |= is_vertex;
  }
  if (fmt == Fmt::ascii) {
    if (!tk.line_tokens(false).empty()) {
      rd.line += header_lines;
      rd.fail("trailing data after the announced elements");
    }
  } else if (bytes.remaining() != 0) {
    bytes.fail(std::to_string(bytes.remaining()) + " bytes of trailing data after the announced elements");
  }
  return m;
}

bool less3(const Point3& a, const Point3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// Binary STL (issue #14): 80-byte header, uint32 n, n × 50 bytes; recognised by the size rule
// 84 + 50·n == file size (a binary header may itself start with "solid").
bool is_binary_stl(const std::string& text) {
  if (text.size() < 84) return false;
  std::uint64_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(text[80 + k]);
  return 84 + 50 * n == text.size();
}

Mesh read_stl_binary(const std::string& text, Reader& rd) {
  Bytes b{text, 80, false, rd};
  const std::uint64_t n = b.raw(4, "the triangle count");
  Mesh m;
  std::map<Point3, std::uint32_t, bool (*)(const Point3&, const Point3&)> index(less3);
  for (std::uint64_t f = 0; f < n; ++f) {
    b.pos += 12;  // the normal is not used (the vertex order defines the orientation)
    std::vector<long> idx;
    for (int k = 0; k < 3; ++k) {
      Rational c[3];
      for (auto& x : c) x = ply_value(b, PlyType::f32);
      Point3 p{c[0], c[1], c[2]};
      auto [it, fresh] = index.emplace(p, static_cast<std::uint32_t>(m.vertices.size()));
      if (fresh) m.vertices.push_back(p);
      idx.push_back(it->second);
    }
    b.pos += 2;  // attribute byte count
    rd.byte = static_cast<long>(b.pos);
    add_polygon(rd, m, idx);
  }
  return m;
}

Mesh read_stl(const std::string& text, Reader& rd) {
  Tokens tk(text, rd);
  auto t = tk.line_tokens(false);
  if (t.empty() || t[0] != "solid") {
    std::string got = "(" + std::to_string(text.size()) + " bytes";
    if (text.size() >= 84) {
      std::uint64_t n = 0;
      for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(text[80 + k]);
      got += ", " + std::to_string(n) + " triangles announced";
    }
    rd.fail("neither ASCII STL ('solid ...') nor binary STL of size 84 + 50·n " + got + ")");
  }
  Mesh m;
  std::map<Point3, std::uint32_t, bool (*)(const Point3&, const Point3&)> index(less3);
  auto expect = [&](std::initializer_list<const char*> words) {
    t = tk.line_tokens(false);
    size_t i = 0;
    for (const char* w : words) {
      if (i >= t.size() || t[i] != w) rd.fail(std::string("expected '") + w + "'");
      ++i;
    }
  };
  for (;;) {
    t = tk.line_tokens(false);
    if (t.empty()) rd.fail("missing 'endsolid'");
    if (t[0] == "endsolid") break;
    if (t[0] != "facet") rd.fail("expected 'facet' or 'endsolid'");
    expect({"outer", "loop"});
    std::vector<long> idx;
    for (int k = 0; k < 3; ++k) {
      t = tk.line_tokens(false);
      if (t.size() != 4 || t[0] != "vertex") rd.fail("expected 'vertex x y z'");
      Point3 p{rd.number(t[1]), rd.number(t[2]), rd.number(t[3])};
      // STL has no indices: vertices are identified by exact coordinate equality
      auto [it, fresh] = index.emplace(p, static_cast<std::uint32_t>(m.vertices.size()));
      if (fresh) m.vertices.push_back(p);
      idx.push_back(it->second);
    }
    expect({"endloop"});
    expect({"endfacet"});
    add_polygon(rd, m, idx);
  }
  return m;
}

// Exact decimal text if the denominator is 2^a 5^b, else "p/q".
std::string coord_text(const Rational& x) {
  mpz_class d = x.get_den();
  long a = 0, b = 0;
  while (mpz_divisible_ui_p(d.get_mpz_t(), 2)) { d /= 2; ++a; }
  while (mpz_divisible_ui_p(d.get_mpz_t(), 5)) { d /= 5; ++b; }
  if (d != 1) return to_string(x);
  const long k = std::max(a, b);
  if (k == 0) return x.get_num().get_str();
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(k));
  mpz_class n = x.get_num() * scale / x.get_den();
  const bool neg = n < 0;
  std::string digits = mpz_class(abs(n)).get_str();
  if (digits.size() <= static_cast<size_t>(k)) digits = std::string(k + 1 - digits.size(), '0') + digits;
  std::string out = digits.substr(0, digits.size() - k) + "." + digits.substr(digits.size() - k);
  return neg ? "-" + out : out;
}

}  // namespace

std::string mesh_format_of(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "obj" || ext == "ply" || ext == "off" || ext == "stl") return ext;
  throw Error(ErrorCode::mesh_syntax, path + ": unknown mesh format '." + ext + "' (obj, ply, off, stl)");
}

Mesh read_mesh_text(const std::string& text, const std::string& format, const std::string& source_name,
                    NumberModel model) {
  Reader rd{source_name, model, 0};
  if (format == "obj") return check_mesh_size(read_obj(text, rd), source_name);
  if (format == "off") return check_mesh_size(read_off(text, rd), source_name);
  if (format == "ply") return check_mesh_size(read_ply(text, rd), source_name);
  if (format == "stl") return check_mesh_size(is_binary_stl(text) ? read_stl_binary(text, rd) : read_stl(text, rd), source_name);
  throw Error(ErrorCode::mesh_syntax, source_name + ": unknown mesh format '" + format + "'");
}

Mesh read_mesh(const std::string& path, NumberModel model) {
  const std::string format = mesh_format_of(path);
  return read_mesh_text(read_text_file(path), format, path, model);
}

std::string off_text(const Mesh& m) {
  std::ostringstream o;
  o << "OFF\n" << m.vertices.size() << ' ' << m.faces.size() << " 0\n";
  for (const Point3& p : m.vertices) o << coord_text(p.x) << ' ' << coord_text(p.y) << ' ' << coord_text(p.z) << '\n';
  for (const auto& f : m.faces) o << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  return o.str();
}

std::string obj_text(const Mesh& m) {
  std::ostringstream o;
  o << "# packoracle: exact coordinates (decimal, or p/q where no finite decimal exists)\n";
  for (const Point3& p : m.vertices) o << "v " << coord_text(p.x) << ' ' << coord_text(p.y) << ' ' << coord_text(p.z) << '\n';
  for (const auto& f : m.faces) o << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  return o.str();
}

void write_off(const Mesh& m, const std::string& path) { write_text_file(path, off_text(m)); }
void write_obj(const Mesh& m, const std::string& path) { write_text_file(path, obj_text(m)); }

Matrix3 quaternion_to_matrix(const Rational& w, const Rational& x, const Rational& y, const Rational& z) {
  const Rational n = w * w + x * x + y * y + z * z;
  if (sgn(n) == 0) throw Error(ErrorCode::invalid_argument, "quaternion (0,0,0,0) is not a rotation");
  Matrix3 r;
  r[0] = {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)};
  r[1] = {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)};
  r[2] = {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z};
  for (auto& row : r)
    for (auto& e : row) e /= n;
  return r;
}

Point3 apply(const Matrix3& r, const Point3& t, const Point3& p) {
  return {r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + t.x, r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + t.y,
          r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z + t.z};
}

Rational determinant(const Matrix3& r) {
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

Mesh transformed(const Mesh& m, const Matrix3& r, const Point3& t) {
  Mesh out;
  out.vertices.reserve(m.vertices.size());
  for (const Point3& p : m.vertices) out.vertices.push_back(apply(r, t, p));
  out.faces = m.faces;
  if (sgn(determinant(r)) < 0)
    for (auto& f : out.faces) std::swap(f[1], f[2]);
  return out;
}

}  // namespace packoracle
