// Where the program finds the files it ships (data_file in commands.h).
#include <filesystem>
#include <system_error>

#include "cli/commands.h"

namespace atomplan::cli {

namespace fs = std::filesystem;

std::string data_file(const std::string& path) {
  std::error_code ec;
  if (fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
  // Installed: PREFIX/bin/atomplan beside PREFIX/share/atomplan.
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = self.parent_path().parent_path() / "share" / "atomplan" / path;
    if (fs::exists(installed, ec)) return installed.string();
  }
  // Run from the build tree.
  const fs::path source = fs::path(ATOMPLAN_SOURCE_DIR) / path;
  if (fs::exists(source, ec)) return source.string();
  return path;
}

}  // namespace atomplan::cli
