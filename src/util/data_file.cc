// Where a program finds the files atomplan ships (util/data_file.h).
#include "util/data_file.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace atomplan {

namespace fs = std::filesystem;

std::string data_file(const std::string& path) {
  std::error_code ec;
  if (fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
  if (const char* dir = std::getenv("ATOMPLAN_DATA_DIR"); dir != nullptr && *dir != '\0') {
    const fs::path given = fs::path(dir) / path;
    if (fs::exists(given, ec)) return given.string();
  }
  // Installed, PREFIX/bin/atomplan beside PREFIX/share/atomplan; in the build
  // tree, BUILD/atomplan beside BUILD/share/atomplan (links to the sources).
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& base : {self.parent_path().parent_path(), self.parent_path()}) {
      const fs::path shipped = base / "share" / "atomplan" / path;
      if (fs::exists(shipped, ec)) return shipped.string();
    }
  }
  return path;
}

}  // namespace atomplan
