// Helpers shared by the tests: a space with a reader wired to the matcher.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "atomspace/atomspace.h"
#include "query/alpha.h"
#include "query/executor.h"

namespace atomplan::testing {

inline query::CogExecute executor() { return query::cog_execute(); }

// A space read as `atomplan run` reads it (alpha-equivalent queries are one atom).
struct Kb {
  Kb() { eval.set_canonicalizer(query::alpha_representatives()); }
  atomspace::AtomSpace space;
  atomese::Evaluator eval{space, executor()};

  void load(const std::string& text) {
    Status s = eval.load_string(text, "test");
    ASSERT_TRUE(s.ok()) << s.error().to_string();
  }
  Error load_error(const std::string& text) {
    Status s = eval.load_string(text, "test.scm");
    EXPECT_FALSE(s.ok()) << "expected an error for: " << text;
    return s.ok() ? Error{} : s.error();
  }
  atomspace::Value value(const std::string& expr) {
    Result<atomspace::Value> r = eval.eval_string(expr, "expr");
    EXPECT_TRUE(r.ok()) << r.error().to_string();
    return r.ok() ? r.value() : atomspace::Value{};
  }
  atomspace::Handle atom(const std::string& expr) {
    atomspace::Value v = value(expr);
    EXPECT_TRUE(v.is_atom()) << expr;
    return v.atom;
  }
  std::string str(atomspace::Handle h) { return atomese::write_compact(space, h); }
  std::size_t arity(atomspace::Handle h) { return space.outgoing(h).size(); }
};

}  // namespace atomplan::testing
