#include "experiments/report/png_export.h"

#include <filesystem>
#include <vector>

#include "experiments/report/external_tool.h"

namespace pitchlab {

std::string FindRsvgConvert() { return FindOnPath("rsvg-convert"); }

std::string SvgToPng(const std::string& tool, const std::string& svg,
                     const std::string& png) {
  const std::filesystem::path target(png);
  const std::string tmp =
      (target.parent_path() / ("." + target.filename().string() + ".tmp")).string();
  // The tool's own messages would interleave with the progress line: they are dropped,
  // and its exit status says whether it worked.
  const std::string why = RunTool({tool, "--format", "png", "--output", tmp, svg});
  std::error_code ec;
  if (why.rfind("cannot ", 0) == 0) return why;
  if (!why.empty()) {
    std::filesystem::remove(tmp, ec);
    return why + " on '" + svg + "'";
  }
  std::filesystem::rename(tmp, png, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return "cannot write '" + png + "': " + ec.message();
  }
  return "";
}

std::string SvgToPngBytes(const std::string& tool, const std::string& svg,
                          std::string* png) {
  const std::string why = RunTool({tool, "--format", "png", svg}, "", png);
  if (why.rfind("cannot ", 0) == 0) return why;
  if (!why.empty()) return why + " on '" + svg + "'";
  if (png->rfind("\x89PNG\r\n\x1a\n", 0) != 0) {
    return "the output of '" + tool + "' on '" + svg + "' is no PNG";
  }
  return "";
}

}  // namespace pitchlab
