// The files atomplan ships (domains/, examples/, web/), wherever the program
// runs from.
#pragma once

#include <string>

namespace atomplan {

// A shipped file named as in the source tree ("domains/manipulation.scm"):
// that path if it exists from the current directory, else under
// $ATOMPLAN_DATA_DIR, else beside the program (PREFIX/share/atomplan/ when
// installed, BUILD/share/atomplan/ in the build tree); `path` itself when
// none has it (the error then names it).
std::string data_file(const std::string& path);

}  // namespace atomplan
