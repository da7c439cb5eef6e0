// Where a program finds its shipped data: next to it, in ../share/hexapod (data_files.h).

#include "robot_model/data_files.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace hexapod {

std::string DataDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  // Without /proc (never on Linux) the rule still gives a path, relative to the working folder.
  const std::filesystem::path bin = ec ? std::filesystem::path("bin") : exe.parent_path();
  return (bin.parent_path() / "share" / "hexapod").string();
}

std::string DataFile(std::string_view relative, const char* env_override) {
  if (env_override) {
    if (const char* env = std::getenv(env_override); env && *env) return env;
  }
  return DataDir() + "/" + std::string(relative);
}

}  // namespace hexapod
