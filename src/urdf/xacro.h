#pragma once
// xacro expansion for LoadUrdf(): a `.xacro` file through an installed `xacro`.
#include <string>

namespace lc3sim::urdf::internal {

// True for a path ending in ".xacro".
bool IsXacroPath(const std::string& path);

// The first executable `program` in the folders of $PATH, or "".
std::string FindOnPath(const std::string& program);

// The URDF text `xacro FILE` prints. Throws InputError naming the file when no xacro is on
// PATH (with the command to run by hand) or when xacro fails (with its standard error).
std::string ExpandXacro(const std::string& path);

}  // namespace lc3sim::urdf::internal
