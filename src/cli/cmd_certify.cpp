// `packoracle certify LAYOUT ...` (issue #3; docs/certify2d.md §6): exact certification of a 2D
// layout in packoracle, jagua-rs/sparrow or Frahan format; batch mode with deterministic output.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "packoracle/certify2d.hpp"
#include "packoracle/certify_json.hpp"
#include "packoracle/emit_smt.hpp"
#include "packoracle/layout_formats.hpp"
#include "packoracle/resource_limits.hpp"
#include "packoracle/svg.hpp"
#include "src/cli/batch_list.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/error_document.hpp"
#include "src/core/worker_threads.hpp"

namespace packoracle::cli {

namespace {

using certify::Layout;
using certify::Report;
using certify::Verdict;

struct CertOpts {
  std::string input, instance, layout, input_format = "auto", numbers = "decimal", touching = "allowed";
  std::string spacing = "0", margin = "0", format = "json", svg, smt, batch, output = "-", shard;
  bool resume = false;
  int jobs = 1, mpfr_bits = 256;
  std::string input_seconds, input_bytes;  // --input-time-limit / --input-memory-limit (issue #13)
};

certify::Options make_options(const CertOpts& o) {
  certify::Options c;
  c.numbers = parse_number_model(o.numbers);
  c.touching = o.touching == "forbidden" ? certify::Touching::forbidden : certify::Touching::allowed;
  // tolerances are user input: read exactly, under the same number model
  c.spacing = apply_number_model(parse_exact(o.spacing), c.numbers);
  c.margin = apply_number_model(parse_exact(o.margin), c.numbers);
  c.mpfr_bits = o.mpfr_bits;
  if (c.spacing < 0 || c.margin < 0) throw Error(ErrorCode::invalid_argument, "--spacing and --margin must be >= 0");
  return c;
}

void write_svg(const Layout& L, const Report& r, const std::string& path) {
  svg::SvgDocument doc("certify " + L.name + ": " + certify::to_string(r.verdict));
  doc.begin_layer("container");
  for (const Polygon& c : r.figure.containers) doc.add_polygon(c, svg::Style::face("#dddddd", 0.5));
  doc.begin_layer("items");
  for (size_t i = 0; i < r.figure.placed.size(); ++i)
    doc.add_polygon(r.figure.placed[i], svg::Style::face("#4a7fc1", 0.35), std::to_string(i));
  doc.begin_layer("violations");
  for (const Polygon& q : r.figure.overlap_regions) doc.add_polygon(q, svg::Style::face("#e00000", 0.9));
  for (const Polygon& q : r.figure.outside_regions) doc.add_polygon(q, svg::Style::face("#ff8c00", 0.9));
  for (const Point2& w : r.figure.witnesses) doc.add_point(w, svg::Style::marker("#d00000", 3.0));
  doc.add_legend(svg::LegendKind::face, svg::Style::face("#4a7fc1", 0.35), "placed item");
  doc.add_legend(svg::LegendKind::face, svg::Style::face("#e00000", 0.9), "overlap region (exact)");
  doc.add_legend(svg::LegendKind::face, svg::Style::face("#ff8c00", 0.9), "outside container / in hole");
  doc.add_legend(svg::LegendKind::marker, svg::Style::marker("#d00000"), "exact witness");
  doc.add_note("overlapping pairs: " + std::to_string(r.overlapping_pairs) + ", outside: " + std::to_string(r.container_violations) +
               ", in holes: " + std::to_string(r.hole_violations) + ", quality zones: " + std::to_string(r.zone_violations) +
               ", touching: " + std::to_string(r.touching_pairs));
  doc.write(path);
}

void write_smt(const Layout& L, const Report& r, const std::string& path) {
  write_text_file(path, emit_smt_certificate(L, r));
}

// Certifies one input file (one or several layouts); returns documents in order.
std::vector<std::pair<Layout, Report>> run_one(const std::string& path, const std::string& instance, const CertOpts& o,
                                               const certify::Options& co) {
  certify::ReadRequest rq;
  rq.layout_path = path;
  if (!instance.empty()) rq.instance_path = instance;
  if (!o.layout.empty()) rq.layout_name = o.layout;
  rq.format = certify::parse_input_format(o.input_format);
  rq.numbers = co.numbers;
  std::vector<std::pair<Layout, Report>> out;
  for (Layout& L : certify::read_layouts(rq)) {
    Report r = certify::certify(L, co);
    if (!L.instance_path.empty() && L.instance_path != path) r.instance = L.instance_path;
    out.emplace_back(std::move(L), std::move(r));
  }
  return out;
}

// The per-input budget of --batch (issue #13): each input gets its own deadline and memory.
limits::Budget input_budget(const CertOpts& o) {
  limits::Budget b;
  if (!o.input_seconds.empty()) b.seconds = std::stod(o.input_seconds);
  if (!o.input_bytes.empty()) b.bytes = limits::parse_bytes(o.input_bytes);
  return b;
}


// One LIST entry's JSON Lines (one line per layout, or one error line) and its rank.
struct EntryResult {
  std::string text, summary;
  int worst = 0;  // 0 ok, 1 undecided, 2 infeasible, 3 error
};

EntryResult certify_entry(const BatchEntry& j, const CertOpts& o, const certify::Options& co) {
  EntryResult res;
  auto error_line = [&](const Error& e) {
    OrderedJson doc = OrderedJson::object();
    doc["file"] = j.layout;
    doc["error"] = error_body(e);
    res.text = doc.dump() + "\n";
  };
  auto limit_line = [&](const Error& e) {  // a limit: this input is undecided, the batch goes on
    OrderedJson doc = OrderedJson::object();
    doc["file"] = j.layout;
    doc["verdict"] = "undecided";
    doc["error"] = error_body(e);
    res.text = doc.dump() + "\n";
    res.worst = 1;
    res.summary = "undecided (" + e.message() + ")";
  };
  try {
    limits::BudgetScope scope(input_budget(o));  // per-input limits (issue #13)
    auto certified = run_one(j.layout_abs, j.instance_abs, o, co);
    limits::checkpoint();  // an overrun recorded inside CGAL (NoRefusalScope) makes the input undecided
    for (auto& [L, r] : certified) {
      OrderedJson doc = OrderedJson::object();
      doc["file"] = j.layout;
      const OrderedJson rd = certify::to_json(r);
      for (auto it = rd.begin(); it != rd.end(); ++it) doc[it.key()] = it.value();
      res.text += doc.dump() + "\n";
      const int w = r.verdict == Verdict::infeasible ? 2 : r.verdict == Verdict::undecided ? 1 : 0;
      res.worst = std::max(res.worst, w);
      res.summary += std::string(res.summary.empty() ? "" : ",") + certify::to_string(r.verdict);
    }
  } catch (const limits::LimitExceeded& e) {
    limit_line(e);
  } catch (const Error& e) {
    error_line(e);
    res.worst = exit_code_for(e.code()) == ExitCode::undecided ? 1 : 3;  // a limit is undecided (exit 4)
    res.summary = std::string("error ") + to_string(e.code());
  } catch (const std::bad_alloc& e) {
    limit_line(limits::to_error(e));
  } catch (const std::exception& e) {  // never let an exception escape a worker thread
    error_line(Error(ErrorCode::internal, e.what()));
    res.worst = 3;
    res.summary = "internal error";
  }
  return res;
}

// Certifies jobs on o.jobs threads; emit(k, result) is called in index order (k = 0, 1, ...) as
// soon as results 0..k are all done, so a streamed output is always a prefix of the full one.
void run_in_order(const std::vector<BatchEntry>& jobs, const CertOpts& o, const certify::Options& co,
                  const std::function<void(size_t, EntryResult&)>& emit) {
  std::vector<std::optional<EntryResult>> results(jobs.size());
  std::atomic<size_t> next{0};
  size_t done = 0, emitted = 0;
  std::mutex mu;
  auto worker = [&] {
    for (size_t k; (k = next++) < jobs.size();) {
      EntryResult r = certify_entry(jobs[k], o, co);
      std::lock_guard<std::mutex> g(mu);
      std::cerr << "certify: [" << ++done << "/" << jobs.size() << "] " << escape_for_display(jobs[k].layout) << ": "
                << escape_for_display(r.summary) << "\n";
      results[k] = std::move(r);
      for (; emitted < jobs.size() && results[emitted]; ++emitted) {
        emit(emitted, *results[emitted]);
        results[emitted]->text.clear();
        results[emitted]->text.shrink_to_fit();
      }
    }
  };
  const int nthreads = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<size_t>(1, jobs.size()))));
  run_worker_threads(nthreads, worker);
}

ExitCode exit_for_worst(int w) {
  return w == 3 ? ExitCode::invalid_input : w == 2 ? ExitCode::negative : w == 1 ? ExitCode::undecided : ExitCode::ok;
}

std::vector<BatchEntry> batch_jobs(const CertOpts& o) {
  std::vector<BatchEntry> jobs = read_batch_list(o.batch);
  if (!o.shard.empty()) jobs = select_shard(std::move(jobs), parse_shard(o.shard));
  return jobs;
}

ExitCode run_batch(const CertOpts& o, const certify::Options& co) {
  const std::vector<BatchEntry> jobs = batch_jobs(o);
  std::string all;
  int worst = 0;
  run_in_order(jobs, o, co, [&](size_t, EntryResult& r) {
    all += r.text;
    worst = std::max(worst, r.worst);
  });
  write_text_file(o.output, all);
  return exit_for_worst(worst);
}

// --resume (issue #9): the results already in OUTPUT are kept, the rest is certified and appended
// as it is done, so a killed run leaves a file the next --resume continues. The last entry found
// in OUTPUT is certified again (its write may have been cut); a partial last line is dropped.
ExitCode run_batch_resume(const CertOpts& o, const certify::Options& co) {
  namespace fs = std::filesystem;
  if (o.output == "-") throw Error(ErrorCode::invalid_argument, "--resume needs -o FILE (the results it continues)");
  const std::vector<BatchEntry> jobs = batch_jobs(o);
  require_distinct(jobs, o.batch);
  std::vector<ResultGroup> kept;
  std::error_code ec;
  if (fs::exists(o.output, ec)) {
    kept = read_result_groups(read_text_file(o.output), o.output, true);
    if (!kept.empty()) kept.pop_back();
  }
  std::unordered_map<std::string, size_t> index;
  for (size_t k = 0; k < jobs.size(); ++k) index.emplace(jobs[k].layout, k);
  std::vector<std::optional<size_t>> have(jobs.size());
  for (size_t g = 0; g < kept.size(); ++g) {
    const auto it = index.find(kept[g].file);
    if (it == index.end())
      throw Error(ErrorCode::invalid_argument, o.output + " has a result for '" + kept[g].file + "', which is not in this batch (" + o.batch +
                                                   (o.shard.empty() ? "" : ", shard " + o.shard) + ")");
    if (have[it->second]) throw Error(ErrorCode::invalid_argument, o.output + " has two results for '" + kept[g].file + "'");
    have[it->second] = g;
  }
  // the kept results, in their order, are rewritten only if they are not a prefix of the batch
  bool prefix = true;
  for (size_t g = 0; g < kept.size(); ++g) prefix = prefix && have[g] == g;
  std::string kept_text;
  int worst = 0;
  for (const ResultGroup& g : kept) {
    kept_text += g.text;
    worst = std::max(worst, g.worst);
  }
  {
    std::ofstream f(o.output, std::ios::binary | std::ios::trunc);
    f << kept_text;
    if (!f) throw Error(ErrorCode::io_error, "cannot write '" + o.output + "'");
  }
  std::vector<BatchEntry> todo;
  std::vector<size_t> todo_index;
  for (size_t k = 0; k < jobs.size(); ++k)
    if (!have[k]) {
      todo.push_back(jobs[k]);
      todo_index.push_back(k);
    }
  std::cerr << "certify: --resume: " << kept.size() << " of " << jobs.size() << " inputs already in " << escape_for_display(o.output) << "\n";
  std::ofstream out(o.output, std::ios::binary | std::ios::app);
  std::vector<std::string> fresh(jobs.size());
  run_in_order(todo, o, co, [&](size_t t, EntryResult& r) {  // runs in a worker: must not throw
    const std::string shown = escape_for_display(r.text);
    out << shown << std::flush;
    if (!prefix) fresh[todo_index[t]] = shown;
    worst = std::max(worst, r.worst);
  });
  out.close();
  if (!out) throw Error(ErrorCode::io_error, "error writing '" + o.output + "'");
  if (!prefix) {  // results of an older run in another order: write the batch's order (atomically)
    std::string all;
    for (size_t k = 0; k < jobs.size(); ++k) all += have[k] ? kept[*have[k]].text : fresh[k];
    const std::string tmp = o.output + ".resume-tmp";
    {
      std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
      f << all;
      if (!f) throw Error(ErrorCode::io_error, "cannot write '" + tmp + "'");
    }
    fs::rename(tmp, o.output);
  }
  return exit_for_worst(worst);
}

}  // namespace

void add_certify_command(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<CertOpts>();
  CLI::App* sub = app.add_subcommand("certify", "Certify a 2D layout exactly: containment, overlaps, demand, orientations, metrics, claims");
  sub->add_option("LAYOUT", o->input, "layout JSON (packoracle layout, jagua-rs/sparrow solution, Frahan fixture); - for stdin");
  sub->add_option("--instance", o->instance, "jagua-rs instance JSON (overrides the solution's \"instance\" key)");
  sub->add_option("--layout", o->layout, "Frahan fixtures: certify only this claimed layout");
  sub->add_option("--input-format", o->input_format, "auto (default), packoracle, jagua, frahan")
      ->check(CLI::IsMember({"auto", "packoracle", "jagua", "frahan"}));
  add_numbers_option(sub, o->numbers);
  sub->add_option("--touching", o->touching, "allowed (default) or forbidden: reject pairs whose boundaries meet")
      ->check(CLI::IsMember({"allowed", "forbidden"}));
  sub->add_option("--spacing", o->spacing, "minimum clearance between items (exact decimal or p/q; default 0)");
  sub->add_option("--margin", o->margin, "minimum clearance to the container boundary (default 0)");
  sub->add_option("--format", o->format, "json (default) or text")->check(CLI::IsMember({"json", "text"}));
  sub->add_option("--svg", o->svg, "write the layout with violations highlighted to this SVG file");
  sub->add_option("--emit-smt", o->smt, "write an SMT-LIB encoding of the placed polygons to this file");
  sub->add_option("--batch", o->batch, "list file: one 'layout [instance]' per line; writes JSON Lines in input order");
  sub->add_option("--shard", o->shard, "I/N: certify only the LIST entries k with k mod N = I (k counts entries from 0; docs/distributed.md)");
  sub->add_flag("--resume", o->resume, "keep the results already in -o FILE, certify the rest, append each as it is done");
  sub->add_option("--jobs", o->jobs, "threads for --batch (output is byte-identical to --jobs 1)")->check(CLI::Range(1, 256));
  sub->add_option("--input-time-limit", o->input_seconds, "--batch: SECONDS per input; past it that input is undecided (resource_limit) and the batch goes on")
      ->check(CLI::PositiveNumber);
  sub->add_option("--input-memory-limit", o->input_bytes, "--batch: BYTES of counted memory per input (suffix K/M/G/T); past it that input is undecided")
      ->check(CLI::Validator([](std::string& s) { try { limits::parse_bytes(s); return std::string(); } catch (const Error& e) { return e.message(); } }, "BYTES"));
  sub->add_option("--mpfr-bits", o->mpfr_bits, "precision of the cos/sin enclosures for angles that are not multiples of 90 (default 256)")
      ->check(CLI::Range(64, 100000));
  sub->add_option("-o,--output", o->output, "output file (- = stdout)");
  sub->callback([o, &runner] {
    runner.action = [o]() -> ExitCode {
      const certify::Options co = make_options(*o);
      if (!o->smt.empty() && (co.spacing > 0 || co.margin > 0 || co.touching == certify::Touching::forbidden)) {
        // closed / quadratic conditions: the slab encoding cannot state them exactly (issue #14)
        std::cerr << "packoracle certify: --emit-smt does not encode --spacing, --margin or --touching forbidden; "
                     "certify without them to emit an SMT certificate\n";
        return ExitCode::usage;
      }
      if (!o->batch.empty()) {
        if (!o->input.empty()) throw Error(ErrorCode::invalid_argument, "give either LAYOUT or --batch, not both");
        if (!o->svg.empty() || !o->smt.empty()) throw Error(ErrorCode::invalid_argument, "--svg/--emit-smt need a single layout, not --batch");
        return o->resume ? run_batch_resume(*o, co) : run_batch(*o, co);
      }
      if (!o->shard.empty() || o->resume) throw Error(ErrorCode::invalid_argument, "--shard and --resume need --batch LIST");
      if (o->input.empty()) throw Error(ErrorCode::invalid_argument, "certify needs LAYOUT or --batch LIST");
      auto results = run_one(o->input, o->instance, *o, co);
      if ((!o->svg.empty() || !o->smt.empty()) && results.size() != 1)
        throw Error(ErrorCode::invalid_argument, "--svg/--emit-smt need a single layout: pass --layout NAME");
      if (!o->svg.empty()) write_svg(results[0].first, results[0].second, o->svg);
      if (!o->smt.empty()) write_smt(results[0].first, results[0].second, o->smt);
      std::string text;
      if (o->format == "text") {
        for (auto& [L, r] : results) text += certify::text_summary(r) + (results.size() > 1 ? "\n" : "");
      } else if (results.size() == 1 && o->layout.empty() && results[0].first.format != "frahan") {
        text = dump(certify::to_json(results[0].second));
      } else if (results.size() == 1 && !o->layout.empty()) {
        text = dump(certify::to_json(results[0].second));
      } else {
        OrderedJson arr = OrderedJson::array();
        for (auto& [L, r] : results) arr.push_back(certify::to_json(r));
        text = dump(arr);
      }
      write_text_file(o->output, text);
      int worst = 0;
      for (auto& [L, r] : results)
        worst = std::max(worst, r.verdict == Verdict::infeasible ? 2 : r.verdict == Verdict::undecided ? 1 : 0);
      return worst == 2 ? ExitCode::negative : worst == 1 ? ExitCode::undecided : ExitCode::ok;
    };
  });
}

}  // namespace packoracle::cli
