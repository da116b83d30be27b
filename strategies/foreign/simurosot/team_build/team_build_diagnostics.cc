#include "strategies/foreign/simurosot/team_build/team_build_diagnostics.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "base/parse_number.h"

namespace pitchlab {
namespace {

// One "FILE:LINE:COL: error: TEXT" (or "fatal error") line of gcc's output.
struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string text;
};

bool ParseDiagnostic(const std::string& s, Diagnostic* d) {
  std::string::size_type at = s.find(": error: ");
  std::string::size_type skip = 9;
  if (at == std::string::npos) {
    at = s.find(": fatal error: ");
    skip = 15;
  }
  if (at == std::string::npos) return false;
  d->text = s.substr(at + skip);
  std::string where = s.substr(0, at);  // FILE:LINE:COL
  int numbers[2] = {0, 0};
  for (int k = 1; k >= 0; --k) {
    const std::string::size_type colon = where.rfind(':');
    if (colon == std::string::npos) return false;
    // gcc writes LINE and COL as plain digits; anything else is not a location.
    const std::optional<std::uint64_t> n =
        ParseUint64(std::string_view(where).substr(colon + 1));
    if (!n || *n > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      return false;
    }
    numbers[k] = static_cast<int>(*n);
    where.resize(colon);
  }
  d->file = where;
  d->line = numbers[0];
  d->column = numbers[1];
  return true;
}

// The text between the first pair of single quotes ("'x' was not declared" -> x).
std::string Quoted(const std::string& text) {
  const std::string::size_type a = text.find('\'');
  const std::string::size_type b = a == std::string::npos ? a : text.find('\'', a + 1);
  return b == std::string::npos ? "" : text.substr(a + 1, b - a - 1);
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// The word that ends just before column `column` (1-based) of `line`.
std::string WordBefore(const std::string& line, int column) {
  std::string::size_type end =
      static_cast<std::string::size_type>(column > 1 ? column - 1 : 0);
  end = std::min(end, line.size());
  while (end > 0 && std::isspace(static_cast<unsigned char>(line[end - 1]))) --end;
  std::string::size_type begin = end;
  while (begin > 0 && IsWordChar(line[begin - 1])) --begin;
  return line.substr(begin, end - begin);
}

// The line (1-based) of a `for (TYPE name ...` above `line` that declares `name`, or 0.
int ForLoopDeclaring(const std::vector<std::string>& lines, int line,
                     const std::string& name) {
  for (int l = line - 1; l >= 1 && l >= line - 300; --l) {
    const std::string& s = lines[static_cast<std::size_t>(l - 1)];
    const std::string::size_type f = s.find("for");
    if (f == std::string::npos || (f > 0 && IsWordChar(s[f - 1]))) continue;
    const std::string::size_type open = s.find('(', f);
    if (open == std::string::npos || s.find_first_not_of(" \t", f + 3) != open) continue;
    const std::string init = s.substr(open + 1, s.find(';', open) - open - 1);
    for (std::string::size_type at = init.find(name); at != std::string::npos;
         at = init.find(name, at + 1)) {
      const bool whole =
          (at == 0 || !IsWordChar(init[at - 1])) &&
          (at + name.size() >= init.size() || !IsWordChar(init[at + name.size()]));
      // A declaration: a type word before the name ("int i", "long i"), not "i = 0".
      if (whole && !WordBefore(init, static_cast<int>(at) + 1).empty()) return l;
    }
  }
  return 0;
}

// Windows API and Microsoft C library names old teams use, and what to use instead.
const std::map<std::string, std::string>& WindowsNames() {
  static const std::map<std::string, std::string> names = {
      {"itoa", "snprintf(buf, size, \"%d\", n)"},
      {"_itoa", "snprintf(buf, size, \"%d\", n)"},
      {"stricmp", "strcasecmp from <strings.h>"},
      {"_stricmp", "strcasecmp from <strings.h>"},
      {"strnicmp", "strncasecmp from <strings.h>"},
      {"_strnicmp", "strncasecmp from <strings.h>"},
      {"strupr", "a loop with toupper"},
      {"_strupr", "a loop with toupper"},
      {"_snprintf", "snprintf"},
      {"sprintf_s", "snprintf"},
      {"strcpy_s", "snprintf or strncpy"},
      {"fopen_s", "fopen"},
      {"_getch", "nothing: there is no console to read from"},
      {"getch", "nothing: there is no console to read from"},
      {"Sleep",
       "nothing: a strategy must not wait (usleep exists, but each call has a time "
       "limit)"},
      {"GetTickCount",
       "nothing, or clock_gettime: a strategy that reads the clock does not play the "
       "same game twice"},
      {"timeGetTime",
       "nothing, or clock_gettime: a strategy that reads the clock does not play the "
       "same game twice"},
      {"QueryPerformanceCounter",
       "nothing, or clock_gettime: a strategy that reads the clock does not play the "
       "same game twice"},
      {"MessageBox", "fprintf(stderr, ...): there is no window to show it in"},
      {"MessageBoxA", "fprintf(stderr, ...): there is no window to show it in"},
      {"OutputDebugString", "fprintf(stderr, ...)"},
      {"OutputDebugStringA", "fprintf(stderr, ...)"},
      {"CreateThread",
       "std::thread, or better nothing: a strategy's threads make games differ"},
  };
  return names;
}

bool IsWindowsOnlyHeader(const std::string& header) {
  std::string h;
  for (char c : header)
    h += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::set<std::string> known = {
      "conio.h",  "mmsystem.h", "tchar.h", "winsock.h", "winsock2.h",
      "direct.h", "process.h",  "io.h",    "atlbase.h", "comdef.h",
      "shlobj.h", "commctrl.h", "mfc.h",   "dos.h"};
  return known.count(h) != 0 || h.rfind("afx", 0) == 0;
}

bool IsV15Name(const std::string& name) {
  static const std::set<std::string> names = {
      "FTOP",      "FBOT",       "GTOPY",
      "GBOTY",     "GRIGHT",     "GLEFT",
      "FRIGHTX",   "FLEFTX",     "PLAYERS_PER_SIDE",
      "FREE_BALL", "PLACE_KICK", "PENALTY_KICK",
      "FREE_KICK", "GOAL_KICK",  "ANYONES_BALL",
      "BLUE_BALL", "YELLOW_BALL"};
  return names.count(name) != 0;
}

class Explainer {
 public:
  explicit Explainer(std::string source_dir) : source_dir_(std::move(source_dir)) {}

  void Compile(const Diagnostic& d);
  void Link(const std::string& line);
  std::vector<std::string> Take() { return std::move(out_); }

 private:
  std::string Where(const Diagnostic& d) const {
    std::error_code ec;
    const std::string rel = std::filesystem::relative(d.file, source_dir_, ec).string();
    return fmt::format("{}:{}", ec || rel.empty() ? d.file : rel, d.line);
  }
  const std::vector<std::string>& Lines(const std::string& file) {
    auto it = files_.find(file);
    if (it == files_.end()) it = files_.emplace(file, ReadLines(file)).first;
    return it->second;
  }
  std::string SourceLine(const Diagnostic& d) {
    const std::vector<std::string>& lines = Lines(d.file);
    return d.line >= 1 && d.line <= static_cast<int>(lines.size())
               ? lines[static_cast<std::size_t>(d.line - 1)]
               : "";
  }
  bool Undeclared(const Diagnostic& d);
  void MissingHeader(const Diagnostic& d);

  std::string source_dir_;
  std::map<std::string, std::vector<std::string>> files_;
  std::set<std::pair<std::string, std::string>> implicit_int_;  // (file, name)
  std::set<std::string> reported_;
  std::vector<std::string> out_;
};

void Explainer::Compile(const Diagnostic& d) {
  const std::string name = Quoted(d.text);
  const std::string where = Where(d);
  const std::string line = SourceLine(d);
  if (d.text.find("No such file or directory") != std::string::npos)
    return MissingHeader(d);
  if (d.text.find("does not name a type") != std::string::npos) {
    const std::string before = WordBefore(line, d.column);
    if (before == "static" || before == "const" || before == "extern" ||
        before == "register" || before == "volatile") {
      implicit_int_.insert({d.file, name});
      out_.push_back(
          fmt::format("{}: `{} {} ...` declares '{}' without a type; old Visual C++ took "
                      "a missing type as "
                      "int, C++ does not. Write `{} int {} ...`.",
                      where, before, name, name, before, name));
      return;
    }
  }
  if (d.text.find("was not declared in this scope") != std::string::npos && Undeclared(d))
    return;
  if ((d.text.find("conflicting declaration") != std::string::npos ||
       d.text.find("redefinition of") != std::string::npos) &&
      IsV15Name(name)) {
    out_.push_back(fmt::format(
        "{}: '{}' is declared twice: by the simulator's Strategy.h (the kit's) and by "
        "the "
        "team with its own value. Include only one of them: the team's own header if it "
        "declares the structs too, else rename the team's constant.",
        where, name));
    return;
  }
  if (d.text.find("SimuroSot layout: ") != std::string::npos) {
    out_.push_back(
        fmt::format("{}: {} -- the structs here do not have the simulator's layout; "
                    "a library built so would read its fields from the wrong place.",
                    where, d.text));
    return;
  }
  out_.push_back(
      fmt::format("{}: {} (not one of the known old-compiler problems: fix it by hand)",
                  where, d.text));
}

bool Explainer::Undeclared(const Diagnostic& d) {
  const std::string name = Quoted(d.text);
  const std::string where = Where(d);
  if (implicit_int_.count({d.file, name}) != 0) return true;  // follows from that one
  if (const int loop = ForLoopDeclaring(Lines(d.file), d.line, name); loop > 0) {
    if (!reported_.insert(d.file + ":for:" + name + ":" + std::to_string(loop)).second)
      return true;
    out_.push_back(
        fmt::format("{}: '{}' is used after the for loop that declares it (line {}); old "
                    "Visual C++ kept "
                    "a for-loop variable alive after the loop, C++ does not. Declare it "
                    "before the loop "
                    "(`int {}; for ({} = ...`).",
                    where, name, loop, name, name));
    return true;
  }
  const auto it = WindowsNames().find(name);
  if (it == WindowsNames().end()) return false;
  out_.push_back(
      fmt::format("{}: '{}' is a Windows or Microsoft C library function that "
                  "Linux does not have; use {}.",
                  where, name, it->second));
  return true;
}

void Explainer::MissingHeader(const Diagnostic& d) {
  const std::string header = d.text.substr(0, d.text.find(": No such file"));
  const std::string where = Where(d);
  if (header.find('\\') != std::string::npos) {
    out_.push_back(
        fmt::format("{}: #include \"{}\" is a Windows path (backslashes); write it with "
                    "'/' and make sure "
                    "the file is in the source folder (a folder outside it, like "
                    "..\\StrategyShell, must "
                    "be copied in).",
                    where, header));
  } else if (IsWindowsOnlyHeader(header)) {
    out_.push_back(
        fmt::format("{}: <{}> is a Windows-only header; remove the #include and "
                    "whatever uses it (the kit provides windows.h, stdafx.h, "
                    "fstream.h and iostream.h only).",
                    where, header));
  } else {
    out_.push_back(
        fmt::format("{}: the header '{}' is neither in the source folder nor a "
                    "system header; add it to the folder.",
                    where, header));
  }
}

void Explainer::Link(const std::string& line) {
  const std::string::size_type u = line.find("undefined reference to `");
  const std::string::size_type m = line.find("multiple definition of `");
  if (u != std::string::npos) {
    std::string name = line.substr(u + 24, line.find('\'', u + 24) - u - 24);
    if (!reported_.insert("undef:" + name).second) return;
    const auto it = WindowsNames().find(name);
    out_.push_back(
        it != WindowsNames().end()
            ? fmt::format("link: '{}' is a Windows function that Linux does not "
                          "have; use {}.",
                          name, it->second)
            : fmt::format("link: '{}' is used but defined in none of the sources "
                          "(a file missing from the folder, or a Windows library).",
                          name));
  } else if (m != std::string::npos) {
    const std::string name = line.substr(m + 24, line.find('\'', m + 24) - m - 24);
    if (!reported_.insert("multi:" + name).second) return;
    out_.push_back(fmt::format(
        "link: '{}' is defined in more than one source (a global variable defined in a "
        "header, or two copies of one file); define it in one .cpp and declare it "
        "`extern` "
        "in the header.",
        name));
  }
}

}  // namespace

std::vector<std::string> ExplainBuildErrors(const std::string& output,
                                            const std::string& source_dir) {
  Explainer explainer(source_dir);
  std::istringstream in(output);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    Diagnostic d;
    if (ParseDiagnostic(line, &d)) {
      explainer.Compile(d);
      any = true;
    } else if (line.find("undefined reference to `") != std::string::npos ||
               line.find("multiple definition of `") != std::string::npos) {
      explainer.Link(line);
      any = true;
    }
  }
  std::vector<std::string> out = explainer.Take();
  if (!any && !output.empty()) out.push_back("the compiler failed:\n" + output);
  return out;
}

std::string ExplainMissingExport(const std::string& function, bool cxx_name,
                                 bool has_def) {
  if (cxx_name) {
    return fmt::format(
        "the library has '{0}' only under a C++ name: declare it extern \"C\" "
        "(`extern \"C\" void {0}(Environment* env)`, or include Strategy.h, "
        "which declares it so).",
        function);
  }
  if (has_def) {
    return fmt::format(
        "the library does not export '{0}': on Windows the .def file named the "
        "exports; on Linux define {0} with C linkage (extern \"C\") and no "
        "`static`.",
        function);
  }
  return fmt::format(
      "the library does not export '{0}': a SimuroSot team defines Create, "
      "Strategy and Destroy with C linkage (extern \"C\").",
      function);
}

std::string BuildReport(const std::string& output, std::size_t sources,
                        const std::vector<std::string>& failed,
                        const std::vector<std::string>& aliases,
                        const std::vector<std::string>& problems, bool ok,
                        const std::string& log_path, const std::string& kept_dir) {
  std::string out;
  if (ok) {
    out += fmt::format(
        "built {} from {} source file(s); it exports Create, Strategy and "
        "Destroy.\n",
        output, sources);
  } else {
    out += fmt::format("could not build {}:\n", output);
    for (const std::string& p : problems) out += "  " + p + "\n";
    if (!failed.empty()) {
      out += "  did not compile:";
      for (const std::string& f : failed) out += " " + f;
      out += "\n";
    }
  }
  if (!aliases.empty()) {
    out += "included with other letter case (Windows file names are not case-sensitive):";
    for (const std::string& a : aliases) out += " " + a + ";";
    out += "\n";
  }
  out += "the compiler's whole output: " + log_path + "\n";
  if (!kept_dir.empty()) out += "build folder kept: " + kept_dir + "\n";
  return out;
}

}  // namespace pitchlab
