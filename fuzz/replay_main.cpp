// Replay driver for the libFuzzer harnesses (issue 20: the fuzz harnesses in CI's sanitizer run).
// libFuzzer needs clang, and CI's sanitized build is GCC's, so this main() stands in for it there:
// it runs LLVMFuzzerTestOneInput on every seed file as it is, then on a fixed number of mutants
// drawn from a seeded generator (bit flips, interesting bytes and numbers, deleted, repeated and
// spliced spans, dictionary tokens). It has no coverage guidance, so it finds less than
// scripts/fuzz; what it buys is that every CI run puts the readers under ASan and UBSan on inputs
// they were never written for, and that a run is reproducible from its seed alone.
//
//   fuzz_replay_read_mesh --format obj --runs 4000 --seed 1 --dict fuzz/obj.dict SEED...
//
// A SEED is a file or a folder (its files, recursively, in sorted order). A finding ends the
// process the harness's way (abort, sanitizer report); the death hook first names the seed and
// mutant and writes the input to --artifacts (default: the working folder), so the failing input
// can be rerun as a seed and copied to tests/data/fuzz-regressions/. An input that runs longer
// than --timeout seconds (default 30) is a finding too.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Present when linked with a sanitizer runtime; null otherwise.
extern "C" __attribute__((weak)) void __sanitizer_set_death_callback(void (*callback)(void));

namespace {

namespace fs = std::filesystem;
using Bytes = std::string;

struct ReplayOptions {
  std::vector<fs::path> seeds;
  std::vector<Bytes> dictionary;
  long runs = 1000;               ///< mutants after the seeds themselves
  std::uint64_t seed = 1;         ///< of the mutation generator
  std::size_t max_len = 16384;    ///< seeds longer than this are cut, mutants kept below it
  fs::path artifacts = ".";
  unsigned timeout_seconds = 30;  ///< an input that runs longer is a finding (a hang)
};

// SplitMix64: a generator whose sequence is the same on every platform and standard library.
struct Generator {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

// What the death hook reports: the input being run and how it was made. Set before every run.
struct Current {
  const Bytes* input = nullptr;
  std::string label;
  fs::path artifact;
} current;

void report_finding() {
  static bool reported = false;  // a sanitizer report can be followed by its own abort
  if (reported || current.input == nullptr) return;
  reported = true;
  // Called from a signal handler too: plain write()s of strings made before the run, no allocation.
  for (const std::string_view part : {std::string_view("fuzz_replay: finding on "), std::string_view(current.label),
                                      std::string_view("; input written to "), std::string_view(current.artifact.native()),
                                      std::string_view("\n")})
    [[maybe_unused]] const ssize_t n = ::write(2, part.data(), part.size());
  const int fd = ::open(current.artifact.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  [[maybe_unused]] const ssize_t m = ::write(fd, current.input->data(), current.input->size());
  ::close(fd);
}

void on_fatal_signal(int signal) {
  report_finding();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// libFuzzer's dictionary format: one "token" per line, optionally name="token", with \\, \" and
// \xNN escapes; '#' starts a comment line.
std::vector<Bytes> read_dictionary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the dictionary");
  std::vector<Bytes> tokens;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t open = line.find('"');
    const std::size_t close = line.rfind('"');
    if (line.empty() || line[0] == '#' || open == std::string::npos || close <= open) continue;
    Bytes token;
    for (std::size_t i = open + 1; i < close; ++i) {
      if (line[i] != '\\' || i + 1 >= close) {
        token += line[i];
      } else if (line[i + 1] == 'x' && i + 3 < close) {
        token += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16));
        i += 3;
      } else {
        token += line[++i];
      }
    }
    tokens.push_back(token);
  }
  return tokens;
}

std::vector<fs::path> seed_files(const std::vector<fs::path>& seeds) {
  std::vector<fs::path> files;
  for (const fs::path& seed : seeds) {
    if (fs::is_directory(seed)) {
      std::vector<fs::path> inside;
      for (const auto& entry : fs::recursive_directory_iterator(seed))
        if (entry.is_regular_file()) inside.push_back(entry.path());
      std::sort(inside.begin(), inside.end());
      files.insert(files.end(), inside.begin(), inside.end());
    } else if (fs::is_regular_file(seed)) {
      files.push_back(seed);
    } else {
      throw std::runtime_error(seed.string() + ": no such seed file or folder");
    }
  }
  return files;
}

Bytes read_bytes(const fs::path& path, std::size_t max_len) {
  std::ifstream in(path, std::ios::binary);
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() > max_len) bytes.resize(max_len);
  return bytes;
}

const char* const kInterestingNumbers[] = {"0", "-1", "1", "2147483647", "2147483648", "-2147483649",
                                           "4294967296", "1e308", "-1e308", "1e-320", "nan", "inf",
                                           "99999999999999999999", "0x10", "1.5", "-0"};
const unsigned char kInterestingBytes[] = {0, 1, 0x7f, 0x80, 0xff, '\n', '\r', ' ', '\t', '-', '.', '9', 'e', '/'};

// Replaces the run of digits (with sign, point and exponent) around a random position.
void replace_a_number(Bytes& b, Generator& g) {
  const auto is_number_char = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e'; };
  std::size_t at = g.below(b.size());
  while (at < b.size() && !std::isdigit(static_cast<unsigned char>(b[at]))) ++at;
  if (at >= b.size()) return;
  std::size_t begin = at, end = at;
  while (begin > 0 && is_number_char(b[begin - 1])) --begin;
  while (end < b.size() && is_number_char(b[end])) ++end;
  b.replace(begin, end - begin, kInterestingNumbers[g.below(std::size(kInterestingNumbers))]);
}

void mutate_once(Bytes& b, const std::vector<Bytes>& seeds, const std::vector<Bytes>& dictionary, Generator& g) {
  const std::size_t span = 1 + g.below(std::min<std::size_t>(64, b.size() + 1));
  switch (g.below(b.empty() ? 2 : 8)) {
    case 0:
      if (!dictionary.empty()) b.insert(g.below(b.size() + 1), dictionary[g.below(dictionary.size())]);
      break;
    case 1: {  // splice: the head of this input, the tail of another
      const Bytes& other = seeds[g.below(seeds.size())];
      b = b.substr(0, g.below(b.size() + 1)) + other.substr(g.below(other.size() + 1));
      break;
    }
    case 2: b[g.below(b.size())] ^= static_cast<char>(1u << g.below(8)); break;
    case 3: b[g.below(b.size())] = static_cast<char>(kInterestingBytes[g.below(std::size(kInterestingBytes))]); break;
    case 4: b.erase(g.below(b.size()), span); break;
    case 5: {  // repeat a span in place: counts and lists that no longer match their items
      const std::size_t at = g.below(b.size());
      b.insert(at, b.substr(at, span));
      break;
    }
    case 6: replace_a_number(b, g); break;
    case 7: b.resize(g.below(b.size())); break;  // truncation
  }
}

void run_one(const Bytes& input, std::string label, const ReplayOptions& options, const std::string& name) {
  current.input = &input;
  current.label = std::move(label);
  current.artifact = options.artifacts / name;
  ::alarm(options.timeout_seconds);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  ::alarm(0);
  current.input = nullptr;
}

int replay(const ReplayOptions& options) {
  const std::vector<fs::path> files = seed_files(options.seeds);
  if (files.empty()) throw std::runtime_error("no seed files");
  std::vector<Bytes> seeds;
  for (const fs::path& file : files) seeds.push_back(read_bytes(file, options.max_len));
  for (std::size_t i = 0; i < seeds.size(); ++i)
    run_one(seeds[i], "seed " + files[i].string(), options, "finding-seed-" + std::to_string(i));
  Generator generator{options.seed};
  for (long run = 0; run < options.runs; ++run) {
    const std::size_t from = static_cast<std::size_t>(run) % seeds.size();
    Bytes mutant = seeds[from];
    const std::size_t stacked = 1 + generator.below(4);
    for (std::size_t k = 0; k < stacked; ++k) mutate_once(mutant, seeds, options.dictionary, generator);
    if (mutant.size() > options.max_len) mutant.resize(options.max_len);
    run_one(mutant, "mutant " + std::to_string(run) + " of " + files[from].string() + " (--seed " +
                        std::to_string(options.seed) + ")",
            options, "finding-mutant-" + std::to_string(run));
  }
  std::printf("fuzz_replay: %zu seeds and %ld mutants (--seed %llu) ran without a finding\n", seeds.size(),
              options.runs, static_cast<unsigned long long>(options.seed));
  return 0;
}

ReplayOptions parse_arguments(int argc, char** argv) {
  ReplayOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--format") ::setenv("TESSELLA_FUZZ_FORMAT", value().c_str(), 1);
    else if (arg == "--runs") options.runs = std::stol(value());
    else if (arg == "--seed") options.seed = std::stoull(value());
    else if (arg == "--max-len") options.max_len = std::stoul(value());
    else if (arg == "--dict") options.dictionary = read_dictionary(value());
    else if (arg == "--artifacts") options.artifacts = value();
    else if (arg == "--timeout") options.timeout_seconds = static_cast<unsigned>(std::stoul(value()));
    else if (arg.rfind("--", 0) == 0) throw std::runtime_error("unknown option " + arg);
    else options.seeds.emplace_back(arg);
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const ReplayOptions options = parse_arguments(argc, argv);
    if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(report_finding);
    std::signal(SIGABRT, on_fatal_signal);
    std::signal(SIGSEGV, on_fatal_signal);
    std::signal(SIGALRM, on_fatal_signal);
    return replay(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz_replay: %s\n", error.what());
    return 2;
  }
}
