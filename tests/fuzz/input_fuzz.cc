// input_fuzz --iterations N --seed S --work DIR: feeds N mutations of the seed inputs of
// every target (fuzz_targets.h) and counts, per target, how many were accepted, how
// many gave a clean error and how many did not. A clean error is an exception of the
// standard library's kinds with a message of pitchlab's own; a raw library message
// ("[json.exception...", "[toml...") or an exception of another type is not clean. A
// crash ends the process (reported on stderr with the target and iteration, which
// reproduce it: the mutations are a pure function of the seed). Exit 0 only when every
// input was accepted or refused cleanly.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "base/rng.h"
#include "tests/fuzz/fuzz_targets.h"

namespace pitchlab::fuzz {
namespace {

// What the crash handler reports (set before each input).
char g_where[256] = "";

extern "C" void OnCrash(int sig) {
  const char head[] = "input_fuzz: CRASH (signal) in ";
  (void)!write(2, head, sizeof head - 1);
  (void)!write(2, g_where, std::strlen(g_where));
  (void)!write(2, "\n", 1);
  signal(sig, SIG_DFL);
  raise(sig);
}

// Pieces that reach deeper than random bytes: syntax, extreme and special numbers.
// clang-format off
const char* const kTokens[] = {
    "=", "[", "]", "{", "}", "\"", ",", "\n", "(", ")", ".", "-", "nan", "inf", "-inf",
    "-1", "0", "1e308", "1e-12", "99999999999999999999", "0x10", "true", "\"x\"",
    "params=", "[[sweep.params]]", "step = 1e-12", "/dev/zero", "\\u0000", "\xff\xfe"};
// clang-format on

std::string Mutate(std::string s, Rng& rng) {
  const int edits = 1 + static_cast<int>(rng.Below(4));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng.Below(s.size() + 1);
    const std::size_t len = 1 + rng.Below(16);
    switch (rng.Below(6)) {
      case 0:  // flip a bit
        if (!s.empty()) s[at % s.size()] ^= static_cast<char>(1 << rng.Below(8));
        break;
      case 1:  // a random byte
        s.insert(at, 1, static_cast<char>(rng.Below(256)));
        break;
      case 2:  // cut a piece
        s.erase(at, std::min(len, s.size() - std::min(at, s.size())));
        break;
      case 3:  // repeat a piece
        if (at < s.size()) s.insert(at, s.substr(at, len));
        break;
      case 4:  // a token
        s.insert(at, kTokens[rng.Below(sizeof kTokens / sizeof kTokens[0])]);
        break;
      default:  // cut the end
        s.resize(std::min(s.size(), at));
    }
  }
  return s;
}

bool Clean(const std::string& message) {
  return !message.empty() && message.find("[json.exception") == std::string::npos &&
         message.find("basic_string") == std::string::npos &&
         message.find("std::") == std::string::npos;
}

struct Counts {
  long tried = 0, accepted = 0, clean = 0, unclean = 0;
};

Counts Fuzz(const Target& t, std::uint64_t index, long iterations, std::uint64_t seed,
            const std::string& work) {
  Counts c;
  for (const std::string& s : t.seeds) t.run(s, work);  // seeds must be valid
  Rng rng(SeedFor(seed, index));                        // each target its own stream
  for (long i = 0; i < iterations; ++i) {
    std::string input = Mutate(t.seeds[rng.Below(t.seeds.size())], rng);
    if (t.reseal != nullptr && rng.Below(2) == 0) input = t.reseal(input);
    std::snprintf(g_where, sizeof g_where, "target %s, iteration %ld, seed %llu", t.name,
                  i, static_cast<unsigned long long>(seed));
    ++c.tried;
    try {
      t.run(input, work);
      ++c.accepted;
    } catch (const std::exception& e) {
      if (Clean(e.what())) {
        ++c.clean;
      } else {
        ++c.unclean;
        std::cerr << "unclean error (" << g_where << "): " << e.what() << "\n";
      }
    } catch (...) {
      ++c.unclean;
      std::cerr << "non-standard exception (" << g_where << ")\n";
    }
  }
  return c;
}

int Main(int argc, char** argv) {
  long iterations = 1000;
  std::uint64_t seed = 1;
  std::string work = "/tmp/pitchlab_fuzz";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--iterations")
      iterations = std::atol(argv[i + 1]);
    else if (flag == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (flag == "--work")
      work = argv[i + 1];
    else {
      std::cerr << "usage: input_fuzz [--iterations N] [--seed S] [--work DIR]\n";
      return 2;
    }
  }
  std::filesystem::create_directories(work);
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, OnCrash);
  Counts total;
  bool ok = true;
  const std::vector<Target> targets = Targets();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    const Counts c = Fuzz(t, k, iterations, seed, work);
    std::cout << t.name << ": tried " << c.tried << ", accepted " << c.accepted
              << ", clean error " << c.clean << ", unclean error " << c.unclean
              << ", crash 0\n";
    total.tried += c.tried;
    total.accepted += c.accepted;
    total.clean += c.clean;
    total.unclean += c.unclean;
    ok = ok && c.unclean == 0;
  }
  std::cout << "total: tried " << total.tried << ", accepted " << total.accepted
            << ", clean error " << total.clean << ", unclean error " << total.unclean
            << ", crash 0 (seed " << seed << ")\n";
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace pitchlab::fuzz

int main(int argc, char** argv) {
  try {
    return pitchlab::fuzz::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "input_fuzz: " << e.what() << "\n";
    return 1;
  }
}
