// `packoracle merge --list LIST SHARD.jsonl... -o ALL.jsonl` (issue #9, docs/distributed.md): joins
// the JSON Lines of certify --batch shards into the LIST's order, byte-identical to one
// `certify --batch LIST`. Each LIST entry must have exactly one result (its lines, keyed by
// "file") across the shards: a missing, duplicated or foreign result is invalid_argument, exit 3,
// and nothing is written. Otherwise the exit code is the one the single batch returns.
#include <iostream>
#include <unordered_map>

#include "packoracle/json_io.hpp"
#include "src/cli/batch_list.hpp"
#include "src/cli/commands.hpp"

namespace packoracle::cli {

namespace {

struct MergeOpts {
  std::string list, output = "-";
  std::vector<std::string> shards;
};

ExitCode run_merge(const MergeOpts& o) {
  const std::vector<BatchEntry> entries = read_batch_list(o.list);
  require_distinct(entries, o.list);
  std::unordered_map<std::string, size_t> index;
  for (size_t k = 0; k < entries.size(); ++k) index.emplace(entries[k].layout, k);
  std::vector<std::string> text(entries.size());
  std::vector<std::string> from(entries.size());
  int worst = 0;
  for (const std::string& shard : o.shards) {
    for (ResultGroup& g : read_result_groups(read_text_file(shard), shard, false)) {
      const auto it = index.find(g.file);
      if (it == index.end())
        throw Error(ErrorCode::invalid_argument, shard + " has a result for '" + g.file + "', which is not in " + o.list);
      if (!from[it->second].empty())
        throw Error(ErrorCode::invalid_argument, "'" + g.file + "' has two results (" + from[it->second] + ", " + shard + ")");
      from[it->second] = shard;
      text[it->second] = std::move(g.text);
      worst = std::max(worst, g.worst);
    }
  }
  size_t missing = 0;
  std::string first;
  for (size_t k = 0; k < entries.size(); ++k)
    if (from[k].empty() && missing++ == 0) first = entries[k].layout;
  if (missing > 0)
    throw Error(ErrorCode::invalid_argument, std::to_string(missing) + " of " + std::to_string(entries.size()) + " entries of " + o.list +
                                                 " have no result in the shards (the first: '" + first + "')");
  std::string all;
  for (const std::string& t : text) all += t;
  write_text_file(o.output, all);
  std::cerr << "merge: " << entries.size() << " entries from " << o.shards.size() << " shard(s)\n";
  return worst == 3 ? ExitCode::invalid_input : worst == 2 ? ExitCode::negative : worst == 1 ? ExitCode::undecided : ExitCode::ok;
}

}  // namespace

void add_merge_command(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<MergeOpts>();
  CLI::App* sub = app.add_subcommand(
      "merge", "Join certify --batch --shard outputs (JSON Lines) in LIST order; each entry exactly once (docs/distributed.md)");
  sub->add_option("SHARDS", o->shards, "the shards' JSON Lines files")->required()->expected(1, -1);
  sub->add_option("--list", o->list, "the LIST the shards were made from")->required();
  sub->add_option("-o,--output", o->output, "merged JSON Lines (- = stdout)");
  sub->callback([o, &runner] { runner.action = [o] { return run_merge(*o); }; });
}

}  // namespace packoracle::cli
