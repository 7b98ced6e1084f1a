// The certify --batch LIST and its JSON Lines results, shared by `certify --batch` (sharding,
// --resume) and `packoracle merge` (issue #9, docs/distributed.md).
#pragma once
#include <string>
#include <vector>

namespace packoracle::cli {

// One LIST entry: "layout [instance]"; blank lines and lines starting with '#' are no entries.
struct BatchEntry {
  std::string layout;        // the token as echoed in "file" (invalid UTF-8 escaped): the entry's key
  std::string instance;
  std::string layout_abs, instance_abs;  // resolved against the LIST's directory
};
std::vector<BatchEntry> read_batch_list(const std::string& list_path);

// --shard I/N: entry k (0-based, counting entries only) belongs to shard k mod N; I in 0..N-1.
struct Shard {
  long index = 0, count = 1;
};
Shard parse_shard(const std::string& text);
std::vector<BatchEntry> select_shard(std::vector<BatchEntry> all, const Shard& s);

// The results of one entry in a JSON Lines file: its consecutive lines with the same "file".
struct ResultGroup {
  std::string file, text;  // text: the lines, each with its '\n'
  int worst = 0;           // 0 ok, 1 undecided, 2 infeasible, 3 error (as run_batch ranks them)
};
// Splits JSON Lines text into groups. A last line without '\n' (a run killed while writing) is
// dropped when drop_partial_tail, else an io_error. A line that is not a batch result: json_syntax.
std::vector<ResultGroup> read_result_groups(const std::string& text, const std::string& source, bool drop_partial_tail);
int severity_of_line(const std::string& line, const std::string& where);
// Throws invalid_argument if two entries share a key (merge and --resume key results by "file").
void require_distinct(const std::vector<BatchEntry>& entries, const std::string& list_path);

}  // namespace packoracle::cli
