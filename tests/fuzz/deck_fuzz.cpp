// deck_fuzz: a mutation fuzzer of the deck loader and validator (talus check without a run).
// From the seed decks it derives decks by byte mutations (flip, insert, delete, repeat a run)
// and token mutations (a value, key or indent replaced by a hostile token; a line repeated,
// dropped or swapped) and loads each with load_deck_text. The contract: a deck comes back or
// a DeckError that names the file; any other exception fails, a crash or a sanitizer report
// fails the test, a hang is caught by its timeout. Failing inputs are written to --save DIR.
//   deck_fuzz [--iterations N] [--seed S] [--save DIR] FILE...   (mutate the files)
//   deck_fuzz --replay FILE...                                     (load the files as they are)
//   deck_fuzz --keep DIR --keep-max N ...   also write the first N accepted decks to DIR (the
//                                           runs of tests/fuzz/run_accepted.py)
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/deck.hpp"

namespace {

const std::vector<std::string> kTokens = {
    "", " ", "\t", "nan", "-nan", ".nan", "-.inf", "inf", "1e400", "-1e400", "1e-400", "-1", "0", "-0",
    "2147483648", "-2147483649", "99999999999999999999", "0x10", "1_000", "true", "no", "~", "null", "[",
    "]", "[1, 2", "[]", "[1, nan]", "{", "}", "{a: 1}", ":", "::", "- x", "- ", "&a", "*a", "*", "!!str",
    "!!binary", "? x", "|", ">", "'", "\"", "'unterminated", "\"\\x00\"", "#", "%YAML 1.1", "---", "...",
    "talus:", "fluid:", "column:", "nscd:", "scene:", "mesh:", "belos:", "ifpack2:", "kind: column",
    "kind: fluid", "kind: bodies", "case: cavity", "\xef\xbb\xbf", "\xff\xfe", "\xc3\x28", "\x00", "\r",
    "\r\n", std::string(300, 'a'), std::string(40, ' '), "1.0e-6", "0.5", "2", "4", "random",
    "gauss_seidel", "jacobi", "none", "file.msh", "/dev/null", "../x"};

std::string read_file(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& t) {
  std::vector<std::string> out;
  std::stringstream s(t);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& ls) {
  std::string t;
  for (const auto& l : ls) t += l + "\n";
  return t;
}

// One to four mutations of `t`.
std::string mutate(std::string t, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return n ? size_t(rng() % n) : 0; };
  auto edit_line = [&](const auto& edit) {  // one random line of t, edited in place
    auto ls = lines_of(t);
    if (ls.empty()) return;
    edit(ls[pick(ls.size())]);
    t = join(ls);
  };
  const int rounds = 1 + int(rng() % 4);
  for (int r = 0; r < rounds; ++r) {
    switch (rng() % 9) {
      case 0:  // flip a bit
        if (!t.empty()) t[pick(t.size())] ^= char(1 << (rng() % 8));
        break;
      case 1:  // insert a random byte
        t.insert(t.begin() + pick(t.size() + 1), char(rng() % 256));
        break;
      case 2:  // delete a run
        if (!t.empty()) {
          size_t a = pick(t.size());
          t.erase(a, 1 + pick(16));
        }
        break;
      case 3: {  // repeat a run
        if (t.empty()) break;
        size_t a = pick(t.size()), n = 1 + pick(32);
        t.insert(a, t.substr(a, n));
        break;
      }
      case 4: case 5:  // replace a value (after ': ') or a whole line's tail with a token
        edit_line([&](std::string& l) {
          auto c = l.find(": ");
          const std::string& tok = kTokens[pick(kTokens.size())];
          if (c != std::string::npos && rng() % 3) l = l.substr(0, c + 2) + tok;
          else l = l.substr(0, l.find_first_not_of(' ') == std::string::npos ? 0 : l.find_first_not_of(' ')) + tok;
        });
        break;
      case 6:  // replace a key
        edit_line([&](std::string& l) {
          auto b = l.find_first_not_of(' '), c = l.find(':');
          if (b != std::string::npos && c != std::string::npos && c > b)
            l = l.substr(0, b) + kTokens[pick(kTokens.size())] + l.substr(c);
        });
        break;
      case 7:  // change an indent
        edit_line([&](std::string& l) {
          if (rng() % 2) l.insert(0, std::string(1 + pick(4), ' '));
          else l.erase(0, std::min(l.find_first_not_of(' '), size_t(1 + pick(4))));
        });
        break;
      default: {  // repeat, drop or swap lines
        auto ls = lines_of(t);
        if (ls.size() < 2) break;
        size_t a = pick(ls.size()), b = pick(ls.size());
        switch (rng() % 3) {
          case 0: ls.insert(ls.begin() + a, ls[b]); break;
          case 1: ls.erase(ls.begin() + a); break;
          default: std::swap(ls[a], ls[b]);
        }
        t = join(ls);
      }
    }
  }
  return t;
}

// The contract on one input: 1 accepted, 0 refused cleanly, -1 broken (why says how).
int load(const std::string& text, const std::string& label, std::string& why) {
  try {
    talus::load_deck_text(text, label);
    return 1;
  } catch (const talus::DeckError& e) {
    if (std::string(e.what()).find(label) != std::string::npos) return 0;
    why = std::string("DeckError without the file name: ") + e.what();
  } catch (const std::exception& e) {
    why = std::string("not a DeckError: ") + e.what();
  } catch (...) {
    why = "an exception that is not a std::exception";
  }
  return -1;
}

}  // namespace

// The scenes' and the fluid's deck checks register themselves at static initialisation
// (the module libraries are object libraries, so every unit is linked); live_checks() proves it by a
// deck only the immersed column's check refuses.
bool live_checks() {
  const std::string immersed =
      "talus:\n  fluid:\n    density: 1000.0\n    case: cavity\n";  // column check: case must be none
  std::string why;
  try {
    talus::load_deck_text(immersed, "live.yaml");
    std::cerr << "deck_fuzz: the immersed column check is not registered in this binary\n";
    return false;
  } catch (const talus::DeckError& e) {
    if (std::string(e.what()).find("fluid/case") == std::string::npos) {
      std::cerr << "deck_fuzz: unexpected refusal: " << e.what() << "\n";
      return false;
    }
  }
  return true;
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (!live_checks()) {
    MPI_Finalize();
    return 1;
  }
  long iterations = 10000;
  unsigned long long seed = 1;
  std::string save, keep;
  long keep_max = 0;
  bool replay = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--iterations" && i + 1 < argc) iterations = std::stol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::stoull(argv[++i]);
    else if (a == "--save" && i + 1 < argc) save = argv[++i];
    else if (a == "--keep" && i + 1 < argc) keep = argv[++i];
    else if (a == "--keep-max" && i + 1 < argc) keep_max = std::stol(argv[++i]);
    else if (a == "--replay") replay = true;
    else files.push_back(a);
  }
  if (files.empty()) {
    std::cerr << "usage: deck_fuzz [--iterations N] [--seed S] [--save DIR] [--replay] FILE...\n";
    return 2;
  }
  std::vector<std::string> seeds;
  for (const auto& f : files) seeds.push_back(read_file(f));
  long failures = 0, accepted = 0, tried = 0;
  auto report = [&](const std::string& text, const std::string& why, long k) {
    ++failures;
    std::cerr << "deck_fuzz: input " << k << ": " << why << "\n";
    if (!save.empty()) {
      std::ofstream(save + "/failure_" + std::to_string(seed) + "_" + std::to_string(k) + ".yaml", std::ios::binary)
          << text;
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  if (replay) {
    for (size_t k = 0; k < seeds.size(); ++k, ++tried) {
      std::string why;
      const int r = load(seeds[k], files[k], why);
      accepted += r == 1;
      if (r < 0) report(seeds[k], files[k] + ": " + why, long(k));
    }
  } else {
    std::mt19937_64 rng(seed);
    for (long k = 0; k < iterations; ++k, ++tried) {
      const std::string text = mutate(seeds[rng() % seeds.size()], rng);
      std::string why;
      const int r = load(text, "fuzz_" + std::to_string(k) + ".yaml", why);
      accepted += r == 1;
      if (r < 0) report(text, why, k);
      if (r == 1 && accepted <= keep_max && !keep.empty())
        std::ofstream(keep + "/accepted_" + std::to_string(seed) + "_" + std::to_string(k) + ".yaml", std::ios::binary)
            << text;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "deck_fuzz: " << tried << " decks (" << accepted << " accepted), " << failures << " failures, " << s
            << " s\n";
  MPI_Finalize();
  return failures ? 1 : 0;
}
