// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// Runs a command-line tool again and again with one of its allocations made to
// fail (fail_alloc_shim, preloaded), and checks that out of memory is always
// either harmless or reported as such:
//
//   oom_sweep --shim <fail_alloc_shim.so> [--once] [--runs <n> | --all]
//             [--lossy] [--expect-exit <code>] [--timeout <seconds>]
//             -- <tool> <arguments...>
//
// First a run with nothing failing gives the reference: exit code (which
// must be --expect-exit's, default 0: a command that fails anyway, a data
// file gone, would make every run "reported" and the sweep prove nothing),
// stdout, stderr, and how many allocations the tool makes. Then, for each chosen
// allocation n (every one with --all; otherwise <n> spread evenly from the
// first to the last, default 40), the tool runs with the n-th allocation
// failing (--once) or the n-th and every later one failing (the default).
// Every such run must end in one of two ways (three with --lossy):
//   unaffected: the reference's exit code, stdout and stderr, byte for byte
//               (the failure was recovered from without a trace);
//   reported:   exit code 1 and a stderr that says memory ran out
//               ("bad_alloc", "out of memory" or "not enough memory"), so
//               that no input is blamed for it;
//   lossy:      with --lossy, exit code 0 and the reference's stdout but for
//               its lines "log <logger>: <count> ...": a count may be lower
//               than the reference's (never higher: records written twice)
//               when stderr names that logger, and says memory ran out (a
//               logger that lost records says so).
// Anything else fails the sweep: a signal (a crash, std::terminate's abort),
// a hang past the timeout, exit 0 with other output (a wrong result given as
// right), another exit code, a sanitizer report (a leak or a memory error on
// the way out), or a message that does not say memory ran out (or says
// "Error: Error: "). The sweep also fails when no run was reported, since
// then the shim failed nothing and the sweep proved nothing.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

struct Options {
  std::string shim;
  bool once = false;
  bool all = false;
  bool lossy = false;
  int expect_exit = 0;
  long runs = 40;
  int timeout_seconds = 30;
  std::vector<std::string> command;
};

struct RunResult {
  bool timed_out = false;
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  std::string out;
  std::string err;
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "oom_sweep: " << problem << "\n"
            << "usage: oom_sweep --shim <so> [--once] [--runs <n> | --all] [--lossy] "
               "[--expect-exit <code>] [--timeout <s>] -- <tool> <args...>\n";
  std::exit(2);
}

Options parseOptions(int argc, char** argv) {
  Options options;
  int i = 1;
  for (; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") {
      ++i;
      break;
    }
    const bool has_value = i + 1 < argc;
    if (arg == "--shim" && has_value) {
      options.shim = argv[++i];
    } else if (arg == "--once") {
      options.once = true;
    } else if (arg == "--all") {
      options.all = true;
    } else if (arg == "--lossy") {
      options.lossy = true;
    } else if (arg == "--expect-exit" && has_value) {
      options.expect_exit = static_cast<int>(std::strtol(argv[++i], nullptr, 10));
    } else if (arg == "--runs" && has_value) {
      options.runs = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--timeout" && has_value) {
      options.timeout_seconds = static_cast<int>(std::strtol(argv[++i], nullptr, 10));
    } else {
      usage("unknown option or missing value: " + arg);
    }
  }
  for (; i < argc; ++i) {
    options.command.emplace_back(argv[i]);
  }
  if (options.shim.empty() || options.command.empty() || options.runs < 1 ||
      options.timeout_seconds < 1) {
    usage("--shim and a command are required");
  }
  return options;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The environment of a run: ours, with the shim preloaded, the sanitizer told
// to accept it first, its error exit code made distinct from the tools' 1,
// LeakSanitizer told what the dynamic loader keeps (`leak_suppressions`), and
// the shim's own variables.
std::vector<std::string> runEnvironment(const Options& options,
                                        const std::string& leak_suppressions,
                                        const std::vector<std::string>& shim_settings) {
  std::vector<std::string> env;
  std::string preload = "LD_PRELOAD=" + options.shim;
  const std::string asan_settings = "verify_asan_link_order=0:exitcode=86";
  const std::string lsan_settings =
      "suppressions=" + leak_suppressions + ":print_suppressions=0";
  std::string asan = "ASAN_OPTIONS=" + asan_settings;
  std::string lsan = "LSAN_OPTIONS=" + lsan_settings;
  std::string ubsan = "UBSAN_OPTIONS=print_stacktrace=1:exitcode=86";
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    if (text.rfind("LD_PRELOAD=", 0) == 0) {
      preload += ":" + text.substr(11);
    } else if (text.rfind("ASAN_OPTIONS=", 0) == 0) {
      asan = text + ":" + asan_settings;
    } else if (text.rfind("LSAN_OPTIONS=", 0) == 0) {
      lsan = text + ":" + lsan_settings;
    } else if (text.rfind("UBSAN_OPTIONS=", 0) == 0) {
      ubsan = text + ":exitcode=86";
    } else if (text.rfind("CANOPY_FAIL_ALLOC_", 0) != 0) {
      env.push_back(text);
    }
  }
  env.push_back(preload);
  env.push_back(asan);
  env.push_back(lsan);
  env.push_back(ubsan);
  env.insert(env.end(), shim_settings.begin(), shim_settings.end());
  return env;
}

// Runs the command with its stdout and stderr in files of `scratch`; kills it
// when it outlives the timeout.
RunResult runOnce(const Options& options, const std::vector<std::string>& shim_settings,
                  const std::string& scratch) {
  const std::string out_path = scratch + "/stdout";
  const std::string err_path = scratch + "/stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const auto& arg : options.command) {
    argv.push_back(const_cast<char*>(arg.c_str()));
  }
  argv.push_back(nullptr);
  std::vector<std::string> env_text =
      runEnvironment(options, scratch + "/leaks.supp", shim_settings);
  std::vector<char*> envp;
  for (auto& entry : env_text) {
    envp.push_back(entry.data());
  }
  envp.push_back(nullptr);

  pid_t pid = -1;
  const int spawned =
      posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    std::cerr << "oom_sweep: cannot run " << argv[0] << ": " << std::strerror(spawned)
              << "\n";
    std::exit(2);
  }

  RunResult result;
  int status = 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(options.timeout_seconds);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!result.timed_out) {
    if (WIFEXITED(status)) {
      result.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      result.signal = WTERMSIG(status);
    }
  }
  result.out = readFile(out_path);
  result.err = readFile(err_path);
  return result;
}

bool contains(const std::string& text, const char* needle) {
  return text.find(needle) != std::string::npos;
}

bool hasCrashReport(const std::string& err) {
  return contains(err, "Sanitizer") || contains(err, "runtime error:") ||
         contains(err, "terminate called");
}

std::vector<std::string> linesOf(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(stream, line);) {
    lines.push_back(line);
  }
  return lines;
}

bool saysOutOfMemory(const std::string& err) {
  return contains(err, "bad_alloc") || contains(err, "out of memory") ||
         contains(err, "not enough memory");
}

// --lossy: `out` is `reference` but for "log <logger>: <count> ..." lines
// whose count is lower, each for a logger that stderr names.
bool lostOnlyWhatWasReported(const std::string& out, const std::string& reference,
                             const std::string& err) {
  const std::vector<std::string> got = linesOf(out);
  const std::vector<std::string> expected = linesOf(reference);
  if (got.size() != expected.size()) {
    return false;
  }
  for (size_t i = 0; i < got.size(); ++i) {
    if (got[i] == expected[i]) {
      continue;
    }
    const size_t colon = expected[i].find(": ");
    if (expected[i].rfind("log ", 0) != 0 || colon == std::string::npos ||
        got[i].compare(0, colon + 2, expected[i], 0, colon + 2) != 0) {
      return false;
    }
    const std::string logger = expected[i].substr(4, colon - 4);
    const long had = std::strtol(expected[i].c_str() + colon + 2, nullptr, 10);
    const long has = std::strtol(got[i].c_str() + colon + 2, nullptr, 10);
    if (has >= had || !contains(err, (logger + ":").c_str())) {
      return false;
    }
  }
  return true;
}

// Empty when the run ended in one of the two accepted ways; otherwise what
// was wrong with it.
std::string verdict(const RunResult& run, const RunResult& reference, bool lossy,
                    bool& reported) {
  reported = false;
  if (run.timed_out) {
    return "did not end within the timeout (a hang)";
  }
  if (run.signal != 0) {
    return std::string("ended by signal ") + strsignal(run.signal);
  }
  if (hasCrashReport(run.err)) {
    return "crash or sanitizer report on stderr";
  }
  if (run.exit_code == reference.exit_code && run.out == reference.out &&
      run.err == reference.err) {
    return "";
  }
  if (run.exit_code == 0 && lossy && reference.exit_code == 0 &&
      saysOutOfMemory(run.err) &&
      lostOnlyWhatWasReported(run.out, reference.out, run.err)) {
    reported = true;  // a log lost what it says it lost; the result is the same
    return "";
  }
  if (run.exit_code == 0) {
    return "exit code 0 with output that differs from the reference run";
  }
  if (run.exit_code != 1) {
    return "exit code " + std::to_string(run.exit_code);
  }
  if (!saysOutOfMemory(run.err)) {
    return "exit code 1 without saying memory ran out";
  }
  if (contains(run.err, "Error: Error: ")) {
    return "a message that repeats its \"Error: \" prefix";
  }
  reported = true;
  return "";
}

// The exit and the end of stderr (a sanitizer's report is longer than a
// line: its first lines say what happened).
std::string describe(const RunResult& run) {
  std::ostringstream text;
  text << "exit " << run.exit_code << ", stderr:";
  const std::vector<std::string> lines = linesOf(run.err);
  const size_t first = lines.size() > 12 ? lines.size() - 12 : 0;
  for (size_t i = first; i < lines.size(); ++i) {
    text << "\n    " << lines[i];
  }
  return text.str();
}

// How to run one failing allocation again by hand.
std::string reproducer(const Options& options, long n) {
  std::ostringstream text;
  text << "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" << options.shim
       << " CANOPY_FAIL_ALLOC_AT=" << n
       << (options.once ? " CANOPY_FAIL_ALLOC_MODE=once" : "");
  for (const auto& arg : options.command) {
    text << " " << arg;
  }
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  // In the working directory (the build tree under ctest): a sweep killed by
  // a timeout leaves its files there, not in /tmp.
  char scratch_template[] = "oom_sweep.XXXXXX";
  if (mkdtemp(scratch_template) == nullptr) {
    std::perror("oom_sweep: mkdtemp");
    return 2;
  }
  const std::string scratch = scratch_template;
  const std::string count_path = scratch + "/count";
  // LeakSanitizer does not count what the dynamic loader allocates (dlopen
  // of a plugin grows the global scope's array) as leaked when the loader
  // calls malloc itself; through the shim the caller is the shim. Only that
  // function: a pattern for the loader's module would also hide a leak of a
  // plugin's static constructor, which the loader runs.
  std::ofstream(scratch + "/leaks.supp") << "leak:add_to_global_resize\n";

  const RunResult reference =
      runOnce(options, {"CANOPY_FAIL_ALLOC_COUNT=" + count_path}, scratch);
  const long total = std::strtol(readFile(count_path).c_str(), nullptr, 10);
  int status = 0;
  if (reference.timed_out || reference.signal != 0 || hasCrashReport(reference.err) ||
      reference.exit_code != options.expect_exit) {
    std::cerr << "oom_sweep: the reference run (nothing failing) did not exit with "
              << options.expect_exit << ": " << describe(reference) << "\n";
    status = 1;
  } else if (total <= 0) {
    std::cerr << "oom_sweep: the shim counted no allocation (was it preloaded?)\n";
    status = 1;
  }

  long failing_runs = 0;
  long reported_runs = 0;
  long unaffected_runs = 0;
  if (status == 0) {
    const long runs = options.all ? total : std::min(options.runs, total);
    long previous = 0;
    for (long i = 0; i < runs; ++i) {
      // Spread from the first allocation to the last, both included.
      const long n = runs == 1 ? 1 : 1 + (i * (total - 1)) / (runs - 1);
      if (n == previous) {
        continue;
      }
      previous = n;
      std::vector<std::string> settings{"CANOPY_FAIL_ALLOC_AT=" + std::to_string(n)};
      if (options.once) {
        settings.emplace_back("CANOPY_FAIL_ALLOC_MODE=once");
      }
      const RunResult run = runOnce(options, settings, scratch);
      bool reported = false;
      const std::string problem = verdict(run, reference, options.lossy, reported);
      if (!problem.empty()) {
        ++failing_runs;
        std::cerr << "allocation " << n << ": " << problem << "\n  " << describe(run)
                  << "\n  again: " << reproducer(options, n) << "\n";
      } else if (reported) {
        ++reported_runs;
      } else {
        ++unaffected_runs;
      }
    }
    std::cout << "oom_sweep: " << total << " allocations; " << reported_runs
              << " runs reported out of memory, " << unaffected_runs
              << " were unaffected, " << failing_runs << " failed ("
              << (options.once ? "one allocation" : "from one on") << " failing)\n";
    if (failing_runs > 0) {
      status = 1;
    } else if (reported_runs == 0) {
      std::cerr << "oom_sweep: no run reported out of memory: the shim failed nothing\n";
      status = 1;
    }
  }
  std::remove((scratch + "/stdout").c_str());
  std::remove((scratch + "/stderr").c_str());
  std::remove(count_path.c_str());
  std::remove((scratch + "/leaks.supp").c_str());
  rmdir(scratch.c_str());
  return status;
}
