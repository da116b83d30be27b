#include "strategies/foreign/simurosot/team_build/team_build.h"

#include <fmt/format.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/text_file.h"
#include "pitchlab_sdk_assets.h"
#include "strategies/foreign/simurosot/team_build/team_build_diagnostics.h"

namespace pitchlab {
namespace fs = std::filesystem;
namespace {

struct Source {
  fs::path path;
  bool cxx = false;
};

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `args` with LC_ALL=C (plain quotes in messages), stderr with stdout; appends the
// command and its output to `log`. Returns the exit code.
int Run(const std::vector<std::string>& args, std::string* output, std::string* log) {
  std::string cmd = "LC_ALL=C";
  for (const std::string& a : args) cmd += " " + Quote(a);
  *log += "$ " + cmd + "\n";
  output->clear();
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) output->append(buf.data(), n);
  const int status = pclose(pipe);
  *log += *output;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<Source> FindSources(const fs::path& dir) {
  std::vector<Source> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = Lower(e.path().extension().string());
    if (ext == ".c") out.push_back({e.path(), false});
    if (ext == ".cpp" || ext == ".cc" || ext == ".cxx" || ext == ".c++") {
      out.push_back({e.path(), true});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Source& a, const Source& b) { return a.path < b.path; });
  return out;
}

void WriteKit(const fs::path& dir) {
  fs::create_directories(dir);
  for (const sdk_assets::SdkFile& f : sdk_assets::kSdkFiles) {
    std::ofstream(dir / std::string(f.name), std::ios::binary) << f.text;
  }
}

// The bare file name of an `#include "X"` or `#include <X>` line; "" for any other line
// and for a name with a folder in it.
std::string IncludedName(const std::string& line) {
  std::string::size_type i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return "";
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || (line[i] != '"' && line[i] != '<')) return "";
  const char close = line[i] == '"' ? '"' : '>';
  const std::string::size_type end = line.find(close, i + 1);
  if (end == std::string::npos) return "";
  const std::string name = line.substr(i + 1, end - i - 1);
  return name.find_first_of("/\\") == std::string::npos ? name : "";
}

// Whether a header's text declares the Environment struct: "} Environment;".
bool DeclaresEnvironment(const std::string& text) {
  for (std::string::size_type at = text.find("Environment"); at != std::string::npos;
       at = text.find("Environment", at + 1)) {
    const std::string::size_type before =
        text.find_last_not_of(" \t\r\n", at == 0 ? 0 : at - 1);
    const std::string::size_type after = text.find_first_not_of(" \t\r\n", at + 11);
    if (at > 0 && before != std::string::npos && text[before] == '}' &&
        after != std::string::npos && text[after] == ';') {
      return true;
    }
  }
  return false;
}

// The file in `dir` whose name is `name` but for case, or "".
fs::path CaseMatch(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (Lower(e.path().filename().string()) == Lower(name)) return e.path();
  }
  return {};
}

// Links in `alias_dir` for every #include "X" / <X> (a bare file name) of the team's
// files that exists only with other letter case: next to the including file, at the
// top of SRC_DIR, or in the kit. Returns the aliases made, "X -> file".
std::vector<std::string> MakeCaseAliases(const fs::path& src, const fs::path& kit,
                                         const fs::path& alias_dir) {
  fs::create_directories(alias_dir);
  std::vector<std::string> made;
  std::set<std::string> seen;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      const std::string name = IncludedName(line);
      if (name.empty()) continue;
      const fs::path here = e.path().parent_path();
      if (fs::exists(here / name) || fs::exists(src / name) || fs::exists(kit / name) ||
          !seen.insert(name).second) {
        continue;
      }
      for (const fs::path& dir : {here, src, kit}) {
        const fs::path target = CaseMatch(dir, name);
        if (target.empty()) continue;
        std::error_code ec;
        fs::create_symlink(target, alias_dir / name, ec);
        if (!ec) made.push_back(name + " -> " + fs::relative(target, src).string());
        break;
      }
    }
  }
  return made;
}

// The team's own headers that declare Environment (a Strategy.h or constants.h of its
// own), compiled alone with the layout check; the problems found.
std::vector<std::string> CheckOwnLayouts(const TeamBuildOptions& o, const fs::path& src,
                                         const std::vector<std::string>& include_flags,
                                         const fs::path& build, std::string* log) {
  std::vector<std::string> problems;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    const std::string ext = Lower(e.path().extension().string());
    if (!e.is_regular_file() || (ext != ".h" && ext != ".hpp")) continue;
    const std::string text = ReadTextFile(e.path().string(), "team header");
    if (!DeclaresEnvironment(text)) continue;
    const fs::path check = build / fmt::format("layout_check_{}.cpp", n++);
    std::ofstream(check) << "#include <windows.h>\n#include \"" << e.path().string()
                         << "\"\n"
                         << (text.find("whoseBall") != std::string::npos
                                 ? "#define SIMUROSOT_WHOSBALL_FIELD whoseBall\n"
                                 : "")
                         << "#include \"simurosot_layout_check.h\"\n";
    std::vector<std::string> args{
        o.cxx,          "-fsyntax-only",     "-w",
        "-fpermissive", "-std=" + o.cxx_std, "-DSTRATEGY_EXPORTS"};
    args.insert(args.end(), include_flags.begin(), include_flags.end());
    args.push_back(check.string());
    std::string out;
    if (Run(args, &out, log) == 0) continue;
    const std::string rel = fs::relative(e.path(), src).string();
    const std::string::size_type at = out.find("SimuroSot layout: ");
    if (at != std::string::npos) {
      std::string what = out.substr(at + 18, out.find('\n', at) - at - 18);
      if (!what.empty() && what.back() == '"') what.pop_back();
      problems.push_back(fmt::format(
          "{}: this header of the team's own declares Environment with a layout other "
          "than the simulator's ({}); a library built with it would read every field "
          "after that one from the wrong place. Make its structs the v1.5a ones (or "
          "include the kit's Strategy.h instead).",
          rel, what));
    }
  }
  return problems;
}

// Create, Strategy and Destroy exported with C linkage; the problems found.
std::vector<std::string> CheckExports(const fs::path& lib, const fs::path& src,
                                      std::string* log) {
  std::string out;
  if (Run({"nm", "-D", "--defined-only", lib.string()}, &out, log) != 0) return {};
  std::set<std::string> names;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find_last_of(' ');
    if (sp != std::string::npos) names.insert(line.substr(sp + 1));
  }
  bool has_def = false;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    has_def = has_def || Lower(e.path().extension().string()) == ".def";
  }
  std::vector<std::string> problems;
  for (const char* fn : {"Create", "Strategy", "Destroy"}) {
    if (names.count(fn) != 0) continue;
    const std::string mangled = fmt::format("_Z{}{}", std::string(fn).size(), fn);
    const bool cxx = std::any_of(names.begin(), names.end(), [&](const std::string& s) {
      return s.rfind(mangled, 0) == 0;
    });
    problems.push_back(ExplainMissingExport(fn, cxx, has_def));
  }
  return problems;
}

// Compiles every source into `build` and, when all compiled, links the library and
// checks its exports; the sources that did not compile and the problems found.
void CompileAndLink(const TeamBuildOptions& o, const std::vector<Source>& sources,
                    const fs::path& src, const fs::path& build,
                    const std::vector<std::string>& includes,
                    std::vector<std::string>* failed, std::vector<std::string>* problems,
                    std::string* log) {
  const auto explain = [&](const std::string& out) {
    for (std::string& p : ExplainBuildErrors(out, src.string())) {
      problems->push_back(std::move(p));
    }
  };
  std::vector<std::string> objects;
  bool any_cxx = false;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Source& s = sources[i];
    any_cxx = any_cxx || s.cxx;
    std::vector<std::string> args{s.cxx ? o.cxx : o.cc, "-c", "-fPIC", "-O2", "-w",
                                  // columns in bytes, not with tabs expanded to 8: the
                                  // explanations index the line's text by them
                                  "-fdiagnostics-column-unit=byte", "-ffp-contract=off",
                                  "-fno-fast-math", "-DSTRATEGY_EXPORTS"};
    // -fno-gnu-unique: g++ gives statics of inline functions and templates
    // STB_GNU_UNIQUE binding, which the dynamic loader shares between every copy of the
    // library in a process; without it, isolate=none copies would share that state.
    if (s.cxx) {
      args.insert(args.end(), {"-std=" + o.cxx_std, "-fpermissive", "-fno-gnu-unique"});
    }
    args.insert(args.end(), includes.begin(), includes.end());
    args.insert(args.end(), o.extra_flags.begin(), o.extra_flags.end());
    const std::string object = (build / fmt::format("{}.o", i)).string();
    args.insert(args.end(), {s.path.string(), "-o", object});
    std::string out;
    if (Run(args, &out, log) == 0) {
      objects.push_back(object);
    } else {
      failed->push_back(fs::relative(s.path, src).string());
      explain(out);
    }
  }
  if (!failed->empty()) return;
  std::vector<std::string> args{any_cxx ? o.cxx : o.cc, "-shared", "-o", o.output};
  args.insert(args.end(), objects.begin(), objects.end());
  args.insert(args.end(), {"-Wl,--no-undefined", "-lm", "-lpthread", "-ldl"});
  std::string out;
  if (Run(args, &out, log) != 0) {
    const std::size_t before = problems->size();
    explain(out);
    if (problems->size() == before) problems->push_back("linking failed:\n" + out);
    return;
  }
  for (std::string& p : CheckExports(o.output, src, log))
    problems->push_back(std::move(p));
}

}  // namespace

TeamBuildResult BuildTeam(const TeamBuildOptions& o) {
  std::error_code ec;
  const fs::path src = fs::absolute(o.source_dir, ec).lexically_normal();
  if (ec || !fs::is_directory(src)) {
    throw std::runtime_error("simurosot build: '" + o.source_dir + "' is not a folder");
  }
  const std::vector<Source> sources = FindSources(src);
  if (sources.empty()) {
    throw std::runtime_error(
        "simurosot build: no C or C++ source (.c, .cpp, .cc, .cxx) in '" + o.source_dir +
        "'");
  }
  std::string dir_template =
      (fs::temp_directory_path() / "pitchlab-team-build-XXXXXX").string();
  if (mkdtemp(dir_template.data()) == nullptr)
    throw std::runtime_error("simurosot build: mkdtemp failed");
  const fs::path build = dir_template;
  const fs::path kit = build / "sdk", aliases = build / "case_aliases";
  WriteKit(kit);
  const std::vector<std::string> alias_list = MakeCaseAliases(src, kit, aliases);
  const std::vector<std::string> includes{"-I" + kit.string(), "-I" + src.string(),
                                          "-I" + aliases.string()};
  TeamBuildResult r;
  r.log_path = o.output + ".build.log";
  std::string log;
  std::vector<std::string> problems = CheckOwnLayouts(o, src, includes, build, &log);

  std::vector<std::string> failed;
  CompileAndLink(o, sources, src, build, includes, &failed, &problems, &log);
  WriteFileAtomically(r.log_path, log);
  if (!o.keep_build_dir) fs::remove_all(build, ec);

  r.ok = problems.empty() && failed.empty();
  r.report = BuildReport(o.output, sources.size(), failed, alias_list, problems, r.ok,
                         r.log_path, o.keep_build_dir ? build.string() : "");
  if (!r.ok) fs::remove(o.output, ec);
  return r;
}

}  // namespace pitchlab
