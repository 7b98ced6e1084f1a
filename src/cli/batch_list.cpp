// LIST parsing, shards and JSON Lines result groups (issue #9; docs/distributed.md).
#include "src/cli/batch_list.hpp"

#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "packoracle/error.hpp"
#include "packoracle/json_io.hpp"

namespace packoracle::cli {

std::vector<BatchEntry> read_batch_list(const std::string& list_path) {
  namespace fs = std::filesystem;
  std::istringstream in(read_text_file(list_path));
  const fs::path base = list_path == "-" ? fs::current_path() : fs::absolute(fs::path(list_path)).parent_path();
  std::vector<BatchEntry> jobs;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    BatchEntry j;
    if (!(ls >> j.layout) || j.layout[0] == '#') continue;
    ls >> j.instance;
    auto resolve = [&](const std::string& p) { return p.empty() || fs::path(p).is_absolute() ? p : (base / p).lexically_normal().string(); };
    j.layout_abs = resolve(j.layout);
    j.instance_abs = resolve(j.instance);
    j.layout = escape_invalid_utf8(j.layout);  // echoed in "file": JSON needs UTF-8 (issue #14 item 6)
    jobs.push_back(std::move(j));
  }
  return jobs;
}

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  auto number = [&](const std::string& s) -> long {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stol(s);
  };
  Shard s;
  if (slash != std::string::npos) {
    s.index = number(text.substr(0, slash));
    s.count = number(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.index < 0 || s.count < 1 || s.index >= s.count)
    throw Error(ErrorCode::invalid_argument, "--shard needs I/N with 0 <= I < N, not '" + text + "'");
  return s;
}

std::vector<BatchEntry> select_shard(std::vector<BatchEntry> all, const Shard& s) {
  std::vector<BatchEntry> out;
  for (size_t k = 0; k < all.size(); ++k)
    if (static_cast<long>(k % static_cast<size_t>(s.count)) == s.index) out.push_back(std::move(all[k]));
  return out;
}

int severity_of_line(const std::string& line, const std::string& where) {
  Json doc;
  try {
    doc = Json::parse(line);
  } catch (const Json::exception&) {
    throw Error(ErrorCode::json_syntax, where + " is not a JSON line");
  }
  if (!doc.is_object() || !doc.contains("file") || !doc["file"].is_string())
    throw Error(ErrorCode::wrong_type, where + " is not a certify --batch result (no \"file\")");
  if (doc.contains("error")) {
    const Json& c = doc["error"]["code"];
    return c.is_string() && c.get<std::string>() == to_string(ErrorCode::resource_limit) ? 1 : 3;
  }
  const Json& v = doc.contains("verdict") ? doc["verdict"] : Json();
  return v == "infeasible" ? 2 : v == "undecided" ? 1 : 0;
}

std::vector<ResultGroup> read_result_groups(const std::string& text, const std::string& source, bool drop_partial_tail) {
  std::vector<ResultGroup> groups;
  size_t pos = 0, lineno = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    ++lineno;
    if (nl == std::string::npos) {
      if (drop_partial_tail) break;
      throw Error(ErrorCode::io_error, source + " ends in a partial line (a run killed while writing? rerun it with --resume)");
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    const std::string where = source + " line " + std::to_string(lineno);
    const int sev = severity_of_line(line, where);
    const std::string file = Json::parse(line)["file"].get<std::string>();
    if (groups.empty() || groups.back().file != file) groups.push_back({file, "", 0});
    groups.back().text += line + "\n";
    groups.back().worst = std::max(groups.back().worst, sev);
  }
  return groups;
}

void require_distinct(const std::vector<BatchEntry>& entries, const std::string& list_path) {
  std::unordered_map<std::string, size_t> seen;
  for (size_t k = 0; k < entries.size(); ++k)
    if (!seen.emplace(entries[k].layout, k).second)
      throw Error(ErrorCode::invalid_argument, list_path + ": '" + entries[k].layout +
                                                   "' is listed twice (merge and --resume tell results apart by their \"file\")");
}

}  // namespace packoracle::cli
