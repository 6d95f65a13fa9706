// The Atomese reader: evaluates OpenCog's Scheme files into an AtomSpace.
//
// It understands the part of Scheme that Atomese files use to build atoms:
// atom constructors by long or short type name, (stv s c), define (of values
// and of functions), let/let*, lambda, begin, set!, use-modules (ignored), and
// cog-execute! / cog-evaluate!, which it hands to an CogExecute so that this
// module does not depend on the pattern matcher. Values on atoms as OpenCog
// keeps them: FloatValue, StringValue, LinkValue, cog-set-value!, cog-value,
// cog-keys; and cog-delete!, cog-delete-recursive!, cog-extract!,
// cog-extract-recursive!. Other modules add procedures by name
// (define_primitive: the storage verbs of persist/verbs.h). Any other Scheme
// form is an "unsupported" error; every error names file:line:column.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "atomese/sexp.h"
#include "atomspace/atomspace.h"
#include "atomspace/value.h"
#include "atomplan/result.h"

namespace atomplan::atomese {

class Evaluator {
 public:
  // Executes (or, when `evaluate` is set, evaluates to a truth value) an atom.
  using CogExecute =
      std::function<Result<atomspace::Value>(atomspace::AtomSpace&, atomspace::Handle, bool evaluate)>;
  // Called with the result of every top-level (cog-execute! ...) form.
  using ResultSink = std::function<void(const atomspace::Value&)>;

  Evaluator(atomspace::AtomSpace& space, CogExecute executor);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  void set_result_sink(ResultSink sink) { sink_ = std::move(sink); }
  // Called with the atom of every top-level form that is an atom (facts,
  // DefineLinks, ...), but not with atoms made inside defines or executions.
  void set_top_level_sink(std::function<void(atomspace::Handle)> sink) { top_sink_ = std::move(sink); }

  // Called with every link the reader builds; returns the atom to use in its
  // place. OpenCog keeps one atom for alpha-equivalent scope links, so the
  // OpenCog-compatible readers pass query::alpha_representatives().
  using Canonicalizer = std::function<atomspace::Handle(atomspace::AtomSpace&, atomspace::Handle)>;
  void set_canonicalizer(Canonicalizer c);

  // A procedure that files may call by name, with its evaluated arguments: a
  // string, number or quoted symbol comes as a StringValue or FloatValue of
  // one member, #f as kNone. An error is reported at the call. Replaces a
  // procedure of the same name (e.g. cog-delete!, which storage extends).
  using Primitive = std::function<Result<atomspace::Value>(atomspace::AtomSpace&, std::span<const atomspace::Value>)>;
  void define_primitive(const std::string& name, Primitive p);

  Status load_file(const std::string& path);
  // Evaluates every form of `text`; `name` is used in error messages.
  Status load_string(std::string_view text, const std::string& name = "");
  // Evaluates the forms of `text` and returns the value of the last one.
  Result<atomspace::Value> eval_string(std::string_view text, const std::string& name = "");

  // Evaluates one already parsed form.
  Result<atomspace::Value> eval_form(const Sexp& form, const std::string& name = "");

  // The atom a top-level (define name <atom>) bound, if any.
  atomspace::Handle lookup_atom(const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ResultSink sink_;
  std::function<void(atomspace::Handle)> top_sink_;
};

// Reads a file's contents; the error names the file.
Result<std::string> read_file(const std::string& path);

}  // namespace atomplan::atomese
