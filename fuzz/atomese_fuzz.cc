// Fuzz target: the Atomese reader and evaluator, with the pattern matcher
// executing every (cog-execute! ...): any text must give atoms or an error
// with file:line:column, never a crash, a leak or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "atomese/reader.h"
#include "atomspace/atomspace.h"
#include "query/executor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan;
  atomspace::AtomSpace space;
  atomese::Evaluator eval(space, query::cog_execute());
  Status st = eval.load_string(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.scm");
  if (!st.ok() && st.error().message.empty()) __builtin_trap();  // every error says what
  return 0;
}
