#pragma once
// Runs the real gimbal binary (GIMBAL_CLI_BINARY) with arguments and standard input, and
// returns its exit status, standard output and standard error; helpers to read its numbers.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace gimbal::test {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

/// A private temporary directory for this test process, removed at exit.
inline const std::string& scratch_dir() {
  struct Dir {
    std::string path;
    Dir() {
      char tmpl[] = "/tmp/gimbal_cli_test_XXXXXX";
      const char* d = mkdtemp(tmpl);
      if (!d) {
        std::perror("mkdtemp");
        std::abort();
      }
      path = d;
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `program args...` with `input` on standard input (through files and /bin/sh).
inline CliResult run_program(const std::string& program, const std::vector<std::string>& args,
                             const std::string& input = "") {
  const std::string base = scratch_dir() + "/run" + std::to_string(::getpid());
  write_file(base + ".in", input);
  std::string cmd = shell_quote(program);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " < " + shell_quote(base + ".in") + " > " + shell_quote(base + ".out") + " 2> " +
         shell_quote(base + ".err");
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  return r;
}

inline CliResult run_cli(const std::vector<std::string>& args, const std::string& input = "") {
  return run_program(GIMBAL_CLI_BINARY, args, input);
}

/// The lines of `text`, without their '\n'.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

/// The numbers of one csv row, read with strtod (an independent reader); `ok` false when a
/// field is not entirely a number.
inline std::vector<double> csv_numbers(const std::string& row, bool* ok = nullptr) {
  std::vector<double> v;
  bool good = true;
  std::size_t i = 0;
  while (i <= row.size()) {
    const std::size_t j = row.find(',', i);
    const std::string field = row.substr(i, j == std::string::npos ? std::string::npos : j - i);
    char* end = nullptr;
    v.push_back(std::strtod(field.c_str(), &end));
    if (field.empty() || *end != '\0') good = false;
    if (j == std::string::npos) break;
    i = j + 1;
  }
  if (ok) *ok = good;
  return v;
}

/// "%.17g" of each value joined by `sep`: text that strtod reads back as the same doubles.
inline std::string exact_row(const std::vector<double>& v, const char* sep = " ") {
  std::string s;
  char buf[40];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += (i ? sep : "") + std::string(buf);
  }
  return s;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace gimbal::test
