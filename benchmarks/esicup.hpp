// Shared by the 2D benchmark runners (bench_nfp.cpp, bench_feasible.cpp): reads ESICUP strip-packing
// instances in the jagua-rs schema (../shared/data/esicup/README.md §4.1) EXACTLY (every literal
// through parse_json_exact / read_number, so "15.0015" is 30003/2000), plus timing helpers.
#pragma once
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"
#include "packoracle/shape.hpp"

namespace bench {

using namespace packoracle;

struct Item {
  long id = 0, demand = 1;
  std::vector<int> quarter_turns;  // allowed orientations that are multiples of 90° (k·90°, CCW)
  Polygon shape;                   // validated, translated so that its bounding box starts at (0, 0)
};
struct Instance {
  std::string name;
  Rational strip_height;
  std::vector<Item> items;
};

inline std::string data_root() {
  if (const char* d = std::getenv("PACKORACLE_DATA")) return d;
  return PACKORACLE_DATA_DEFAULT;
}

inline Polygon at_origin(const Polygon& p) {
  const Box2 b = bounding_box(p);
  return translated(p, Point2{-b.min.x, -b.min.y});
}

inline Instance load_instance(const std::string& path) {
  const Json doc = read_json_file(path);
  Instance inst;
  inst.name = doc.at("name").get<std::string>();
  inst.strip_height = read_number(doc.at("strip_height"), NumberModel::decimal, path + ".strip_height");
  const Json& items = doc.at("items");
  for (size_t i = 0; i < items.size(); ++i) {
    const Json& it = items[i];
    const std::string where = path + ".items[" + std::to_string(i) + "]";
    Item item;
    item.id = it.at("id").get<long>();
    item.demand = it.contains("demand") ? it.at("demand").get<long>() : 1;
    if (it.contains("allowed_orientations")) {
      for (const Json& o : it.at("allowed_orientations")) {
        const Rational deg = read_number(o, NumberModel::decimal, where + ".allowed_orientations");
        const Rational k = deg / 90;
        if (k.get_den() == 1) item.quarter_turns.push_back(static_cast<int>(((k.get_num().get_si() % 4) + 4) % 4));
      }
    }
    if (item.quarter_turns.empty()) item.quarter_turns.push_back(0);
    const Json& shape = it.at("shape");
    const std::string type = shape.at("type").get<std::string>();
    const Json& data = shape.at("data");
    Ring outer;
    std::vector<Ring> holes;
    if (type == "simple_polygon") {
      outer = read_ring(data, NumberModel::decimal, where + ".shape.data");
    } else if (type == "polygon") {
      outer = read_ring(data.at("outer"), NumberModel::decimal, where + ".shape.data.outer");
      if (data.contains("inner"))
        for (const Json& h : data.at("inner")) holes.push_back(read_ring(h, NumberModel::decimal, where + ".inner"));
    } else if (type == "rectangle") {
      const Rational x = read_number(data.at("x_min"), NumberModel::decimal, where),
                     y = read_number(data.at("y_min"), NumberModel::decimal, where),
                     w = read_number(data.at("width"), NumberModel::decimal, where),
                     h = read_number(data.at("height"), NumberModel::decimal, where);
      outer = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
    } else {
      throw Error(ErrorCode::invalid_argument, where + ": unsupported shape type " + type);
    }
    item.shape = at_origin(make_polygon(outer, holes, static_cast<long>(i)));
    inst.items.push_back(std::move(item));
  }
  return inst;
}

inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ','))
    if (!x.empty()) out.push_back(x);
  return out;
}

using Clock = std::chrono::steady_clock;
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double median() const {
    if (v.empty()) return 0;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    const size_t n = s.size();
    return n % 2 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
  }
  double mean() const { return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
  double total() const { return std::accumulate(v.begin(), v.end(), 0.0); }
};

inline std::string fmt(double x, int prec = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

}  // namespace bench
