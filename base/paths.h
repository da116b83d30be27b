// Where a relative path in a file or a spec is read from: its base folder, the folder
// of the file that names it, so that a config finds the files beside it whatever the
// current directory.
#pragma once

#include <string>

namespace pitchlab {

// `path` as read from the base folder `base_dir`: unchanged when it is absolute or
// `base_dir` is "" (the current directory), else base_dir/path, lexically normalised.
std::string PathInBase(const std::string& base_dir, const std::string& path);

// The base folder of the paths a file names: the absolute folder of `file` ("" when
// `file` is "": no file, the current directory).
std::string BaseDirOf(const std::string& file);

}  // namespace pitchlab
