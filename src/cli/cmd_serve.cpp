// `packoracle serve` (issue #9, docs/serve.md): one JSON request per line on stdin or a loopback
// TCP port, one JSON response per line. Each request runs as its own process: the packoracle
// binary itself (/proc/self/exe) with the argv the request stands for, so a response is the CLI's
// output by construction; a request that crashes, hangs or runs out of memory takes down only
// its process (killed at its deadline), never the server.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "packoracle/json_io.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/error_document.hpp"

namespace packoracle::cli {

namespace {

constexpr size_t kMaxRequestBytes = size_t(64) << 20;  // longer lines: error response, skipped
constexpr double kBackstopGrace = 2.0;                 // s past the limit before SIGKILL

// ---- raw JSON spans: ids, numbers and inline documents are passed on as the bytes sent --------
struct Span {
  size_t b = 0, e = 0;
};

size_t skip_ws(const std::string& s, size_t i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  return i;
}

// End of the JSON value starting at i (the text was already validated by the parser).
size_t value_end(const std::string& s, size_t i) {
  if (s[i] == '"') {
    for (++i; s[i] != '"'; ++i)
      if (s[i] == '\\') ++i;
    return i + 1;
  }
  if (s[i] == '{' || s[i] == '[') {
    int depth = 0;
    for (;; ++i) {
      const char c = s[i];
      if (c == '"') {
        i = value_end(s, i) - 1;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if (c == '}' || c == ']') {
        if (--depth == 0) return i + 1;
      }
    }
  }
  while (i < s.size() && std::strchr(",}] \t\r\n", s[i]) == nullptr) ++i;
  return i;
}

// Members (decoded key, raw value span) of the object at span `o`, in order.
std::vector<std::pair<std::string, Span>> object_members(const std::string& s, Span o) {
  std::vector<std::pair<std::string, Span>> out;
  size_t i = skip_ws(s, o.b + 1);
  while (s[i] != '}') {
    const size_t ke = value_end(s, i);
    const std::string key = Json::parse(s.substr(i, ke - i)).get<std::string>();
    i = skip_ws(s, skip_ws(s, ke) + 1);  // past ':'
    const size_t ve = value_end(s, i);
    out.push_back({key, {i, ve}});
    i = skip_ws(s, ve);
    if (s[i] == ',') i = skip_ws(s, i + 1);
  }
  return out;
}

std::vector<Span> array_elements(const std::string& s, Span a) {
  std::vector<Span> out;
  size_t i = skip_ws(s, a.b + 1);
  while (s[i] != ']') {
    const size_t ve = value_end(s, i);
    out.push_back({i, ve});
    i = skip_ws(s, ve);
    if (s[i] == ',') i = skip_ws(s, i + 1);
  }
  return out;
}

std::string text_of(const std::string& s, Span x) { return s.substr(x.b, x.e - x.b); }

// ---- a request, translated to the CLI invocation it stands for ---------------------------------
struct Invocation {
  std::vector<std::string> argv;                             // after the program name
  std::vector<std::pair<std::string, std::string>> files;    // inline files: name, bytes
  double time_limit = 0;                                     // 0 = none
};

void check_file_name(const std::string& name, const std::string& where) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || name.find('\0') != std::string::npos)
    throw Error(ErrorCode::invalid_argument, where + ": an inline file name must be a plain name (no '/'), not '" + name + "'");
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// {"$text": "...", "$name": "stone.obj"}: an inline text file (meshes, lists, any non-JSON input).
bool is_text_file(const Json& v) {
  if (!v.is_object() || !v.contains("$text")) return false;
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "$text" && it.key() != "$name") return false;
  return true;
}

class RequestBuilder {
 public:
  RequestBuilder(const std::string& line, Invocation& inv) : s_(line), inv_(inv) {}

  // One CLI token for the value at `sp` (of option/positional `key`, element index `idx` or -1).
  std::string token(const Json& v, Span sp, const std::string& key, long idx) {
    const std::string where = "args." + key + (idx >= 0 ? "[" + std::to_string(idx) + "]" : "");
    if (v.is_string()) {
      // parse_json_exact keeps number literals as strings: the raw text tells them apart
      return s_[sp.b] == '"' ? v.get<std::string>() : text_of(s_, sp);
    }
    if (v.is_number()) return text_of(s_, sp);
    if (is_text_file(v)) {
      if (!v.at("$text").is_string() || (v.contains("$name") && !v.at("$name").is_string()))
        throw Error(ErrorCode::wrong_type, where + ": \"$text\" and \"$name\" must be strings");
      const std::string name = v.contains("$name") ? v.at("$name").get<std::string>() : default_name(key, idx, ".txt");
      check_file_name(name, where);
      add_file(name, v.at("$text").get<std::string>(), where);
      return name;
    }
    if (v.is_object() || v.is_array()) {
      const std::string name = default_name(key, idx, ".json");
      add_file(name, text_of(s_, sp), where);
      return name;
    }
    throw Error(ErrorCode::wrong_type, where + " must be a string, a number, a document or {\"$text\": ...}");
  }

  void add_file(const std::string& name, std::string bytes, const std::string& where) {
    for (auto& f : inv_.files)
      if (f.first == name) throw Error(ErrorCode::invalid_argument, where + ": inline file '" + name + "' given twice");
    inv_.files.push_back({name, std::move(bytes)});
  }

 private:
  static std::string default_name(const std::string& key, long idx, const char* ext) {
    return key + (idx >= 0 ? "." + std::to_string(idx) : "") + ext;
  }
  const std::string& s_;
  Invocation& inv_;
};

// Output files are the caller's business: the response carries the document.
bool is_output_option(const CLI::Option* o) {
  for (const std::string& n : o->get_lnames())
    if (n == "output" || n == "svg" || n == "emit-smt") return true;
  return false;
}

Invocation translate(const std::string& line, const Json& req, CLI::App& root) {
  Invocation inv;
  RequestBuilder rb(line, inv);
  check_keys(req, {"id", "command", "args", "files", "time_limit"}, "request");
  const Json& cmd = require(req, "command", "request");
  if (!cmd.is_string()) throw Error(ErrorCode::wrong_type, "request.command must be a string");
  const std::string command = cmd.get<std::string>();
  CLI::App* sub = nullptr;
  try {
    sub = command == "serve" || command == "merge" ? nullptr : root.get_subcommand(command);
  } catch (const CLI::OptionNotFound&) {
  }
  if (sub == nullptr) throw Error(ErrorCode::invalid_argument, "unknown command '" + command + "'");
  const Json& args = require(req, "args", "request");
  if (!args.is_object()) throw Error(ErrorCode::wrong_type, "request.args must be an object");
  Span args_span, files_span;
  for (auto& [k, sp] : object_members(line, {skip_ws(line, 0), line.size()})) {
    if (k == "args") args_span = sp;
    if (k == "files") files_span = sp;
  }
  if (req.contains("time_limit")) {
    const Json& t = req.at("time_limit");
    const Rational q = read_number(t, NumberModel::decimal, "request.time_limit");
    if (q < 0) throw Error(ErrorCode::invalid_argument, "request.time_limit must be >= 0");
    inv.time_limit = to_double(q);
  }
  if (req.contains("files")) {
    const Json& f = req.at("files");
    if (!f.is_object()) throw Error(ErrorCode::wrong_type, "request.files must be an object {name: document or text}");
    for (auto& [name, sp] : object_members(line, files_span)) {
      check_file_name(name, "request.files");
      const Json& v = f.at(name);
      rb.add_file(name, v.is_string() ? v.get<std::string>() : text_of(line, sp), "request.files." + name);
    }
  }
  const auto opts = sub->get_options();
  std::vector<const CLI::Option*> positionals;
  for (const CLI::Option* o : opts)
    if (o->get_positional() && !o->nonpositional()) positionals.push_back(o);
  auto find_named = [&](const std::string& key) -> const CLI::Option* {
    std::string k = key;
    for (char& c : k) c = c == '_' ? '-' : c;
    for (const CLI::Option* o : opts)
      for (const std::string& n : o->get_lnames())
        if (n == k) return o;
    return nullptr;
  };
  std::vector<std::string> pos_tokens(positionals.size());
  std::vector<bool> pos_given(positionals.size(), false);
  inv.argv.push_back(command);
  for (auto& [key, sp] : object_members(line, args_span)) {
    const Json& v = args.at(key);
    long pi = -1;
    for (size_t i = 0; i < positionals.size(); ++i) {
      const std::string& pn = positionals[i]->get_name(true);
      if (key == pn || (key == lower(pn) && find_named(key) == nullptr)) pi = static_cast<long>(i);
    }
    if (pi >= 0) {
      pos_tokens[pi] = rb.token(v, sp, key, -1);
      pos_given[pi] = true;
      continue;
    }
    const CLI::Option* o = find_named(key);
    if (o == nullptr || key == "help") throw Error(ErrorCode::unknown_key, "args: '" + key + "' is not an argument of " + command);
    if (is_output_option(o))
      throw Error(ErrorCode::invalid_argument, "args." + key + ": serve returns the document in the response; it writes no output files");
    const std::string flag = "--" + o->get_lnames().front();
    if (o->get_expected_max() == 0) {  // a flag
      if (!v.is_boolean()) throw Error(ErrorCode::wrong_type, "args." + key + " is a flag: true or false");
      if (v.get<bool>()) inv.argv.push_back(flag);
    } else if (v.is_array() && o->get_items_expected_max() > 1) {
      const auto el = array_elements(line, sp);
      for (size_t i = 0; i < el.size(); ++i) inv.argv.push_back(flag + "=" + rb.token(v[i], el[i], key, static_cast<long>(i)));
    } else {
      inv.argv.push_back(flag + "=" + rb.token(v, sp, key, -1));
    }
  }
  // positionals after "--", so a value such as "-1" is never read as an option
  size_t last = 0;
  for (size_t i = 0; i < positionals.size(); ++i)
    if (pos_given[i]) last = i + 1;
  if (last > 0) inv.argv.push_back("--");
  for (size_t i = 0; i < last; ++i) {
    if (!pos_given[i])
      throw Error(ErrorCode::missing_key, "args: '" + lower(positionals[i]->get_name(true)) + "' is needed before '" +
                                              lower(positionals[last - 1]->get_name(true)) + "'");
    inv.argv.push_back(pos_tokens[i]);
  }
  return inv;
}

// ---- running one invocation -------------------------------------------------------------------
// Each --jobs slot owns a worker: a fresh single-threaded packoracle process (exec'd with the
// hidden `serve --worker-fd`). Per request the worker forks, and the child enters the CLI's own
// run_command_line() (what main calls) with the request's argv, stdout/stderr on memory files, in the request's directory: a
// process exactly like `packoracle ARGV` run there, without paying an exec per request. A fork of
// a single-threaded process is safe; the multithreaded server itself only ever fork+execs.
struct Outcome {
  int exit = 0;
  std::string out, err;
};

struct ServerConfig {
  std::string self_exe;
  double time_limit = 0;     // per request, s (0 = none)
  long memory_limit_mb = 0;  // per request address space (0 = none)
};

std::string time_limit_text(double s) {
  std::ostringstream t;
  t.precision(17);
  t << s;
  return t.str();
}

// framing between server and worker: u32 length-prefixed strings
void put_u32(std::string& b, uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); }
void put_str(std::string& b, const std::string& s) {
  put_u32(b, static_cast<uint32_t>(s.size()));
  b += s;
}
bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}
bool read_exact(int fd, char* p, size_t n) {
  while (n > 0) {
    const ssize_t r = read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<size_t>(r);
  }
  return true;
}
bool send_message(int fd, const std::string& payload) {
  std::string b;
  put_str(b, payload);
  return write_all(fd, b.data(), b.size());
}
bool receive_message(int fd, std::string& payload) {
  uint32_t n = 0;
  if (!read_exact(fd, reinterpret_cast<char*>(&n), 4)) return false;
  payload.assign(n, '\0');
  return read_exact(fd, payload.data(), n);
}
struct Unpacker {
  const std::string& s;
  size_t p = 0;
  uint32_t u32() {
    if (p + 4 > s.size()) throw Error(ErrorCode::internal, "serve: truncated worker message");
    uint32_t v;
    std::memcpy(&v, s.data() + p, 4);
    p += 4;
    return v;
  }
  std::string str() {
    const uint32_t n = u32();
    if (p + n > s.size()) throw Error(ErrorCode::internal, "serve: truncated worker message");
    std::string r = s.substr(p, n);
    p += n;
    return r;
  }
};

std::string read_memfd(int fd) {
  std::string s;
  lseek(fd, 0, SEEK_SET);
  char buf[65536];
  for (ssize_t n; (n = read(fd, buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    s.append(buf, static_cast<size_t>(n));
  }
  return s;
}

}  // namespace
}  // namespace packoracle::cli


namespace packoracle::cli {
namespace {

// Worker side: runs one request (argv after the program name) and waits for it, at most until
// limit + grace; never throws past its own errors (they become the response).
Outcome execute(const std::vector<std::string>& argv_in, const std::vector<std::pair<std::string, std::string>>& files,
                double limit, const ServerConfig& cfg) {
  namespace fs = std::filesystem;
  std::string dir;
  if (!files.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "packoracle-serve-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw Error(ErrorCode::io_error, "serve: cannot create a request directory");
    dir = tmpl;
  }
  struct Cleanup {
    std::string d;
    ~Cleanup() {
      std::error_code ec;
      if (!d.empty()) std::filesystem::remove_all(d, ec);
    }
  } cleanup{dir};
  for (auto& [name, bytes] : files) {
    std::ofstream f(dir + "/" + name, std::ios::binary);
    f << bytes;
    if (!f) throw Error(ErrorCode::io_error, "serve: cannot write the inline file '" + name + "'");
  }
  std::vector<std::string> args{cfg.self_exe};
  if (limit > 0) {  // the CLI's own watchdog answers (the CLI's document); the kill below is a backstop
    args.push_back("--time-limit");
    args.push_back(time_limit_text(limit));
  }
  if (cfg.memory_limit_mb > 0) {  // the CLI's own counted --memory-limit answers (undecided, exit 4)
    args.push_back("--memory-limit");
    args.push_back(std::to_string(cfg.memory_limit_mb) + "M");
  }
  args.insert(args.end(), argv_in.begin(), argv_in.end());
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const int out = memfd_create("packoracle-stdout", MFD_CLOEXEC), err = memfd_create("packoracle-stderr", MFD_CLOEXEC);
  if (out < 0 || err < 0) {
    if (out >= 0) close(out);
    if (err >= 0) close(err);
    throw Error(ErrorCode::resource_limit, "serve: out of file descriptors");
  }
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    signal(SIGPIPE, SIG_DFL);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    dup2(out, 1);
    dup2(err, 2);
    if (!dir.empty() && chdir(dir.c_str()) != 0) _exit(127);
    if (cfg.memory_limit_mb > 0) {  // backstop only: 2x the limit + 1 GiB of address space
      const rlim_t m = (static_cast<rlim_t>(cfg.memory_limit_mb) * 2 + 1024) << 20;
      struct rlimit rl{m, m};
      setrlimit(RLIMIT_AS, &rl);
    }
    const int rc = run_command_line(static_cast<int>(args.size()), cargv.data());
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(rc);
  }
  if (pid < 0) {
    close(out);
    close(err);
    throw Error(ErrorCode::resource_limit, "serve: cannot start a process for the request");
  }
  const bool timed = limit > 0 && limit <= 1e9;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(timed ? static_cast<long long>(std::ceil((limit + kBackstopGrace) * 1e3)) : 0);
  bool killed = false;
  int status = 0;
  const int pfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  for (;;) {
    const pid_t w = waitpid(pid, &status, timed ? WNOHANG : 0);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    if (timed && w == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline && !killed) {
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
        killed = true;
      }
      const long long left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
      const int ms = killed ? 100 : static_cast<int>(std::max<long long>(1, std::min<long long>(left, 1 << 30)));
      if (pfd >= 0) {
        pollfd p{pfd, POLLIN, 0};
        poll(&p, 1, ms);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(std::min(ms, 2)));
      }
    }
  }
  if (pfd >= 0) close(pfd);
  Outcome oc;
  oc.out = read_memfd(out);
  oc.err = read_memfd(err);
  close(out);
  close(err);
  if (killed) {
    const Error e(ErrorCode::resource_limit, "time limit of " + std::to_string(limit) + " s reached (the server stopped the request)");
    OrderedJson doc = OrderedJson::object();
    doc["verdict"] = "undecided";
    doc["error"] = error_body(e);
    return {static_cast<int>(ExitCode::undecided), dump(doc), "packoracle: undecided: time limit reached\n"};
  }
  if (WIFEXITED(status)) {
    oc.exit = WEXITSTATUS(status);
    return oc;
  }
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  const bool memory = sig == SIGABRT && cfg.memory_limit_mb > 0 && oc.err.find("allocate") != std::string::npos;
  const Error e = memory ? Error(ErrorCode::resource_limit, "out of memory (memory limit of " + std::to_string(cfg.memory_limit_mb) + " MiB)")
                         : Error(ErrorCode::internal, "the request's process ended on signal " + std::to_string(sig) + " (" + strsignal(sig) + ")");
  return {static_cast<int>(exit_code_for(e.code())), error_document_text(e), oc.err + error_stderr_text(e)};
}

std::string pack_outcome(const Outcome& oc) {
  std::string b;
  put_u32(b, static_cast<uint32_t>(oc.exit));
  put_str(b, oc.out);
  put_str(b, oc.err);
  return b;
}

// The worker loop (`serve --worker-fd FD`): one request at a time until the server closes FD.
ExitCode run_worker(int fd, const ServerConfig& cfg) {
  for (std::string msg; receive_message(fd, msg);) {
    Outcome oc;
    try {
      Unpacker u{msg};
      std::vector<std::string> argv(u.u32());
      for (auto& a : argv) a = u.str();
      std::vector<std::pair<std::string, std::string>> files(u.u32());
      for (auto& f : files) {
        f.first = u.str();
        f.second = u.str();
      }
      const std::string limit = u.str();
      oc = execute(argv, files, limit.empty() ? 0 : std::stod(limit), cfg);
    } catch (const Error& e) {
      oc = {static_cast<int>(exit_code_for(e.code())), error_document_text(e), error_stderr_text(e)};
    } catch (const std::exception& e) {
      const Error x(ErrorCode::internal, e.what());
      oc = {static_cast<int>(ExitCode::internal), error_document_text(x), error_stderr_text(x)};
    }
    if (!send_message(fd, pack_outcome(oc))) break;
  }
  return ExitCode::ok;
}

// Server side: one worker process per --jobs slot, restarted if it dies.
class WorkerHandle {
 public:
  explicit WorkerHandle(const ServerConfig& cfg) : cfg_(cfg) {}
  ~WorkerHandle() { stop(); }
  Outcome run(const Invocation& inv) {
    double limit = cfg_.time_limit;
    if (inv.time_limit > 0 && (limit == 0 || inv.time_limit < limit)) limit = inv.time_limit;
    std::string msg;
    put_u32(msg, static_cast<uint32_t>(inv.argv.size()));
    for (const auto& a : inv.argv) put_str(msg, a);
    put_u32(msg, static_cast<uint32_t>(inv.files.size()));
    for (const auto& [name, bytes] : inv.files) {
      put_str(msg, name);
      put_str(msg, bytes);
    }
    put_str(msg, limit > 0 ? time_limit_text(limit) : "");
    for (int attempt = 0; attempt < 2; ++attempt) {  // a dead worker is restarted once
      if (fd_ < 0) start();
      std::string reply;
      if (send_message(fd_, msg) && receive_message(fd_, reply)) {
        Unpacker u{reply};
        Outcome oc;
        oc.exit = static_cast<int>(u.u32());
        oc.out = u.str();
        oc.err = u.str();
        return oc;
      }
      stop();
    }
    throw Error(ErrorCode::internal, "serve: the worker process for this request died");
  }

 private:
  void start() {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) throw Error(ErrorCode::resource_limit, "serve: cannot create a worker");
    std::vector<std::string> args{cfg_.self_exe, "serve", "--worker-fd", "3"};
    if (cfg_.memory_limit_mb > 0) {
      args.push_back("--request-memory-limit");
      args.push_back(std::to_string(cfg_.memory_limit_mb));
    }
    std::vector<char*> cargv;
    for (auto& a : args) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {  // multithreaded parent: async-signal-safe calls only, then exec
      const int devnull = open("/dev/null", O_RDWR);
      dup2(devnull, 0);
      dup2(devnull, 1);
      dup2(sv[1], 3);
      signal(SIGPIPE, SIG_DFL);
      execv(cargv[0], cargv.data());
      _exit(127);
    }
    close(sv[1]);
    if (pid < 0) {
      close(sv[0]);
      throw Error(ErrorCode::resource_limit, "serve: cannot start a worker process");
    }
    fd_ = sv[0];
    pid_ = pid;
  }
  void stop() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
    pid_ = -1;
  }
  const ServerConfig& cfg_;
  int fd_ = -1;
  pid_t pid_ = -1;
};

// ---- responses --------------------------------------------------------------------------------
std::string json_string(const std::string& s) {
  return OrderedJson(s).dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

std::string response_line(const std::string& id_raw, const Outcome& oc) {
  return "{\"id\":" + id_raw + ",\"exit\":" + std::to_string(oc.exit) + ",\"stdout\":" + json_string(oc.out) +
         ",\"stderr\":" + json_string(oc.err) + "}\n";
}

Outcome error_outcome(const Error& e) {
  return {static_cast<int>(exit_code_for(e.code())), error_document_text(e), error_stderr_text(e)};
}

// The whole life of one request line: never throws.
std::string handle(const std::string& raw_line, CLI::App& root, WorkerHandle& worker) {
  std::string line = raw_line;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::string id = "null";
  try {
    if (!is_valid_utf8(line)) throw Error(ErrorCode::json_syntax, "request: the line is not valid UTF-8");
    const Json req = parse_json_exact(line, "request");
    if (!req.is_object()) throw Error(ErrorCode::wrong_type, "request must be a JSON object");
    for (auto& [k, sp] : object_members(line, {skip_ws(line, 0), line.size()}))
      if (k == "id") id = text_of(line, sp);
    return response_line(id, worker.run(translate(line, req, root)));
  } catch (const Error& e) {
    return response_line(id, error_outcome(e));
  } catch (const std::bad_alloc&) {
    return response_line(id, error_outcome(Error(ErrorCode::resource_limit, "serve: out of memory")));
  } catch (const std::exception& e) {
    return response_line(id, error_outcome(Error(ErrorCode::internal, e.what())));
  }
}

// ---- connections, queue, workers --------------------------------------------------------------
struct Connection {
  int out_fd;
  std::mutex mu;
  std::condition_variable cv;
  long in_flight = 0;
  bool broken = false;

  void write_line(const std::string& s) {
    std::lock_guard<std::mutex> g(mu);
    size_t off = 0;
    while (!broken && off < s.size()) {
      const ssize_t n = send_or_write(s.data() + off, s.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) broken = true;  // the client went away: drop its responses, keep serving
      else off += static_cast<size_t>(n);
    }
  }
  ssize_t send_or_write(const char* p, size_t n) {
    const ssize_t r = send(out_fd, p, n, MSG_NOSIGNAL);
    return r < 0 && errno == ENOTSOCK ? write(out_fd, p, n) : r;
  }
  void finished() {
    std::lock_guard<std::mutex> g(mu);
    --in_flight;
    cv.notify_all();
  }
  void wait_idle() {
    std::unique_lock<std::mutex> g(mu);
    cv.wait(g, [&] { return in_flight == 0; });
  }
};

struct Task {
  std::shared_ptr<Connection> conn;
  std::string line;
};

class Server {
 public:
  Server(CLI::App& root, ServerConfig cfg, int jobs) : root_(root), cfg_(std::move(cfg)), capacity_(2 * static_cast<size_t>(jobs)) {
    for (int t = 0; t < jobs; ++t) workers_.emplace_back([this] { work(); });
  }
  ~Server() {
    {
      std::lock_guard<std::mutex> g(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
  }
  // Blocks while the queue is full: memory stays bounded whatever the request rate.
  void submit(const std::shared_ptr<Connection>& c, std::string line) {
    {
      std::lock_guard<std::mutex> g(c->mu);
      ++c->in_flight;
    }
    std::unique_lock<std::mutex> g(mu_);
    space_.wait(g, [&] { return queue_.size() < capacity_; });
    queue_.push_back({c, std::move(line)});
    cv_.notify_one();
  }
  // Reads lines from fd until EOF; each is one request (an over-long line is answered and skipped).
  void read_requests(int fd, const std::shared_ptr<Connection>& c) {
    std::string pending;
    bool overlong = false;
    char buf[65536];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      size_t from = 0;
      for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
        if (buf[i] != '\n') continue;
        if (!overlong) pending.append(buf + from, i - from);
        deliver(c, pending, overlong);
        pending.clear();
        overlong = false;
        from = i + 1;
      }
      if (!overlong) pending.append(buf + from, static_cast<size_t>(n) - from);
      if (pending.size() > kMaxRequestBytes) {
        overlong = true;
        pending.clear();
        pending.shrink_to_fit();
      }
    }
    if (!pending.empty() || overlong) deliver(c, pending, overlong);
    c->wait_idle();
  }

 private:
  void deliver(const std::shared_ptr<Connection>& c, std::string& line, bool overlong) {
    if (overlong) {
      const Error e(ErrorCode::resource_limit, "request longer than " + std::to_string(kMaxRequestBytes) + " bytes: skipped");
      c->write_line(response_line("null", error_outcome(e)));
      return;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) return;  // blank lines are no requests
    submit(c, std::move(line));
  }
  void work() {
    WorkerHandle worker(cfg_);
    for (;;) {
      Task t;
      {
        std::unique_lock<std::mutex> g(mu_);
        cv_.wait(g, [&] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;
        t = std::move(queue_.front());
        queue_.pop_front();
        space_.notify_one();
      }
      t.conn->write_line(handle(t.line, root_, worker));
      t.conn->finished();
    }
  }

  CLI::App& root_;
  ServerConfig cfg_;
  size_t capacity_;
  std::mutex mu_;
  std::condition_variable cv_, space_;
  std::deque<Task> queue_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

// --listen HOST:PORT, loopback only (the server runs whatever files the account can read).
sockaddr_in parse_listen(const std::string& text) {
  const size_t colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  if (host != "127.0.0.1" && host != "localhost")
    throw Error(ErrorCode::invalid_argument, "--listen: only the loopback address 127.0.0.1 is served, not '" + host + "'");
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 0 || p > 65535) throw Error(ErrorCode::invalid_argument, "--listen: bad port '" + port + "'");
  a.sin_port = htons(static_cast<uint16_t>(p));
  return a;
}

[[noreturn]] void serve_tcp(Server& server, const std::string& listen) {
  const sockaddr_in addr = parse_listen(listen);
  const int s = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (s < 0 || bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || ::listen(s, 64) != 0)
    throw Error(ErrorCode::io_error, "--listen " + listen + ": " + std::strerror(errno));
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  getsockname(s, reinterpret_cast<sockaddr*>(&bound), &len);
  // the chosen port (for --listen 127.0.0.1:0) is the first line on stderr
  std::cerr << "packoracle serve: listening on 127.0.0.1:" << ntohs(bound.sin_port) << std::endl;
  for (;;) {
    const int c = accept4(s, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) {
      if (errno != EINTR) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // EMFILE & co: keep serving
      continue;
    }
    std::thread([&server, c] {
      auto conn = std::make_shared<Connection>();
      conn->out_fd = c;
      server.read_requests(c, conn);
      close(c);
    }).detach();
  }
}

}  // namespace

void add_serve_command(CLI::App& app, Runner& runner) {
  struct Opts {
    std::string listen, time_limit;
    int jobs = 1;
    long memory_mb = 0;
    int worker_fd = -1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("serve", "Answer JSON requests, one per line, with the CLI's documents (docs/serve.md)");
  sub->add_option("--listen", o->listen, "serve TCP on 127.0.0.1:PORT (0 = any free port, printed on stderr) instead of stdin/stdout");
  sub->add_option("--jobs", o->jobs, "requests run at once (responses come in completion order)")->check(CLI::Range(1, 256));
  sub->add_option("--request-time-limit", o->time_limit, "SECONDS per request: past it the response is undecided (exit 4)");
  sub->add_option("--request-memory-limit", o->memory_mb, "MiB of address space per request (0 = none)")->check(CLI::Range(0L, 1L << 30));
  sub->add_option("--worker-fd", o->worker_fd, "internal: run as a request worker on this socket")->group("");
  CLI::App* root = &app;
  sub->callback([o, root, &runner] {
    runner.action = [o, root]() -> ExitCode {
      ServerConfig cfg;
      std::error_code ec;
      cfg.self_exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
      if (ec) throw Error(ErrorCode::internal, "serve: cannot find its own executable");
      if (!o->time_limit.empty()) {
        const Rational q = parse_exact(o->time_limit);
        if (q < 0) throw Error(ErrorCode::invalid_argument, "--request-time-limit must be >= 0");
        cfg.time_limit = to_double(q);
      }
      cfg.memory_limit_mb = o->memory_mb;
      if (o->worker_fd >= 0) return run_worker(o->worker_fd, cfg);
      signal(SIGPIPE, SIG_IGN);
      Server server(*root, cfg, o->jobs);
      if (!o->listen.empty()) serve_tcp(server, o->listen);
      auto conn = std::make_shared<Connection>();
      conn->out_fd = 1;
      server.read_requests(0, conn);
      return ExitCode::ok;
    };
  });
}

}  // namespace packoracle::cli
