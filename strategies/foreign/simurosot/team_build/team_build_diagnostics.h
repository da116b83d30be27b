// Plain-words explanations of why an old SimuroSot team's sources did not build with
// g++/gcc on Linux (strategies/foreign/simurosot/team_build/team_build.h). Each known
// problem of code written for Visual C++ 6 gets one sentence with FILE:LINE, what is
// wrong and what to change:
//   - a declaration without a type (`static record = 2;`: VC6 took it as int);
//   - a for-loop variable used after its loop (VC6 kept it in scope);
//   - a missing header: a Windows-only one (afx*.h, conio.h, mmsystem.h...), a path with
//     backslashes, or one not in the source folder;
//   - a Windows API or Microsoft C library function (Sleep, GetTickCount, MessageBox,
//     itoa, stricmp...), at compile or at link time;
//   - a v1.5a name (GLEFT, FTOP, FREE_BALL...) the team declares again with another
//     value;
//   - a symbol defined twice;
//   - an entry point missing from the library: not exported with C linkage, or named
//     only in a .def file.
// Any other error is listed as the compiler gave it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pitchlab {

// Explanations of the errors in `output` (the LC_ALL=C output of one compile or of the
// link), paths shown relative to `source_dir`; one per problem, never empty when
// `output` holds an error.
std::vector<std::string> ExplainBuildErrors(const std::string& output,
                                            const std::string& source_dir);

// Why the library does not export `function` (Create, Strategy or Destroy): `cxx_name`
// when it has the function under a C++ (mangled) name; `has_def` when the sources
// come with a .def file.
std::string ExplainMissingExport(const std::string& function, bool cxx_name,
                                 bool has_def);

// The report of a build: what was built, or what stops it.
std::string BuildReport(const std::string& output, std::size_t sources,
                        const std::vector<std::string>& failed,
                        const std::vector<std::string>& aliases,
                        const std::vector<std::string>& problems, bool ok,
                        const std::string& log_path, const std::string& kept_dir);

}  // namespace pitchlab
