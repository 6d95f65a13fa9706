#include "atomese/reader.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <variant>

#include "atomese/writer.h"

namespace atomplan::atomese {

using atomspace::AtomSpace;
using atomspace::Handle;
using atomspace::TruthValue;
using atomspace::Type;
using atomspace::TypeRegistry;
using atomspace::Value;
namespace types = atomspace::types;

Result<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open file: " + std::string(std::strerror(errno)), path};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

struct EvalError {
  std::string message;
  int line;
  int column;
};

struct Env;
using EnvPtr = std::shared_ptr<Env>;

struct Closure {
  std::vector<std::string> params;
  std::vector<const Sexp*> body;
  EnvPtr env;
  std::string name;
};

struct Unspecified {};
struct Symbol {
  std::string name;
};

// What a Scheme expression evaluates to.
using SVal = std::variant<Unspecified, Value, TruthValue, std::string, double, Symbol, std::shared_ptr<Closure>>;

struct Env {
  std::map<std::string, SVal, std::less<>> vars;
  EnvPtr parent;
  SVal* find(std::string_view name) {
    for (Env* e = this; e != nullptr; e = e->parent.get()) {
      auto it = e->vars.find(name);
      if (it != e->vars.end()) return &it->second;
    }
    return nullptr;
  }
};

std::string describe(const SVal& v) {
  switch (v.index()) {
    case 0: return "nothing";
    case 1: return std::get<Value>(v).is_atom() ? "an atom" : "a value that is not an atom";
    case 2: return "a truth value";
    case 3: return "a string";
    case 4: return "a number";
    case 5: return "a symbol";
    default: return "a function";
  }
}

}  // namespace

struct Evaluator::Impl {
  AtomSpace& space;
  CogExecute executor;
  Canonicalizer canonicalizer;
  EnvPtr global = std::make_shared<Env>();
  std::vector<std::unique_ptr<Sexp>> programs;  // kept alive for closures
  int call_depth = 0;

  std::vector<std::weak_ptr<Env>> envs;  // every environment made, to break closure cycles at the end

  std::map<std::string, Primitive, std::less<>> primitives;

  Impl(AtomSpace& s, CogExecute e) : space(s), executor(std::move(e)) { define_value_procedures(); }
  ~Impl() {
    // A closure holds its environment, which may hold the closure: clear them all.
    global->vars.clear();
    for (auto& w : envs) {
      if (auto e = w.lock()) e->vars.clear();
    }
  }
  EnvPtr make_env(const EnvPtr& parent) {
    auto e = std::make_shared<Env>();
    e->parent = parent;
    if ((envs.size() & (envs.size() - 1)) == 0) {
      std::erase_if(envs, [](const std::weak_ptr<Env>& w) { return w.expired(); });
    }
    envs.push_back(e);
    return e;
  }

  // The fast path: builds the atom written at text[pos] if it is a plain atom
  // -- type constructors, string and number names, (stv s c) -- with no
  // comments, escapes or Scheme names inside. Returns undefined (and builds
  // nothing more) when it is not; the general evaluator then reads the form
  // and reports any error with its position. `end` is set past the form.
  Handle fast_atom(std::string_view t, std::size_t pos, std::size_t& end, std::optional<TruthValue>& tv, int depth) {
    auto ws = [&](std::size_t& p) {
      while (p < t.size() && (t[p] == ' ' || t[p] == '\n' || t[p] == '\t' || t[p] == '\r')) ++p;
    };
    auto delim = [&](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '(' || c == ')'; };
    if (depth > 200 || pos >= t.size() || t[pos] != '(') return Handle();
    std::size_t p = pos + 1;
    std::size_t name_start = p;
    while (p < t.size() && !delim(t[p]) && t[p] != '"' && t[p] != ';') ++p;
    std::string_view head = t.substr(name_start, p - name_start);
    if (head == "stv") {
      double v[2];
      for (double& d : v) {
        ws(p);
        std::size_t q = p;
        while (q < t.size() && !delim(t[q])) ++q;
        auto res = std::from_chars(t.data() + p, t.data() + q, d);
        if (res.ec != std::errc() || res.ptr != t.data() + q || !(d >= 0 && d <= 1)) return Handle();  // NaN too
        p = q;
      }
      ws(p);
      if (p >= t.size() || t[p] != ')') return Handle();
      tv = TruthValue{v[0], v[1]};
      end = p + 1;
      return Handle();  // a truth value, not an atom: `tv` is set
    }
    auto type = TypeRegistry::instance().find(head);
    if (!type || *type == types::kAtom || *type == types::kLink || global->find(head) != nullptr) return Handle();
    std::optional<TruthValue> my_tv;
    if (TypeRegistry::instance().is_node(*type)) {
      ws(p);
      if (p >= t.size()) return Handle();
      std::string_view node_name;
      std::string number;
      if (t[p] == '"') {
        std::size_t q = p + 1;
        while (q < t.size() && t[q] != '"' && t[q] != '\\') ++q;
        if (q >= t.size() || t[q] != '"') return Handle();
        node_name = t.substr(p + 1, q - p - 1);
        p = q + 1;
      } else {
        return Handle();
      }
      if (*type == types::kNumberNode || *type == types::kTypeNode) return Handle();  // names need checking
      ws(p);
      if (p < t.size() && t[p] == '(') {
        std::size_t q = 0;
        fast_atom(t, p, q, my_tv, depth + 1);
        if (!my_tv) return Handle();
        p = q;
        ws(p);
      }
      if (p >= t.size() || t[p] != ')') return Handle();
      Handle h = space.add_node(*type, node_name);
      if (my_tv) space.set_tv(h, *my_tv);
      end = p + 1;
      return h;
    }
    std::vector<Handle> out;
    for (;;) {
      ws(p);
      if (p >= t.size()) return Handle();
      if (t[p] == ')') break;
      if (t[p] != '(') return Handle();
      std::size_t q = 0;
      std::optional<TruthValue> child_tv;
      Handle c = fast_atom(t, p, q, child_tv, depth + 1);
      if (child_tv && !c) {
        my_tv = child_tv;
      } else if (!c) {
        return Handle();
      } else {
        out.push_back(c);
      }
      p = q;
    }
    if (*type == types::kDefineLink || *type == types::kDeleteLink) return Handle();  // may fail or vanish
    Handle h = space.add_link(*type, std::move(out));
    if (canonicalizer) h = canonicalizer(space, h);
    if (my_tv) space.set_tv(h, *my_tv);
    end = p + 1;
    return h;
  }

  [[noreturn]] static void fail(const Sexp& at, std::string msg) { throw EvalError{std::move(msg), at.line, at.column}; }

  // Evaluation nests as deep as the forms (and as a recursive function
  // calls itself); bounded so that no input overflows the stack, with room
  // for AddressSanitizer's larger frames.
  static constexpr int kMaxEvalDepth = 1000;
  int eval_depth_ = 0;
  SVal eval(const Sexp& s, const EnvPtr& env) {
    if (eval_depth_ >= kMaxEvalDepth) {
      fail(s, "evaluation nested deeper than " + std::to_string(kMaxEvalDepth) +
                  " levels (a deeply nested form, or a function that calls itself without end)");
    }
    ++eval_depth_;
    struct Leave {
      int& depth;
      ~Leave() { --depth; }
    } leave{eval_depth_};
    return eval_nested(s, env);
  }
  SVal eval_nested(const Sexp& s, const EnvPtr& env) {
    switch (s.kind) {
      case Sexp::Kind::kString: return s.text;
      case Sexp::Kind::kNumber: {
        double d = 0;
        auto res = std::from_chars(s.text.data(), s.text.data() + s.text.size(), d);
        if (res.ec != std::errc() || res.ptr != s.text.data() + s.text.size()) fail(s, "bad number '" + s.text + "'");
        return d;
      }
      case Sexp::Kind::kQuote: {
        const Sexp& d = s.children[0];
        if (d.kind == Sexp::Kind::kSymbol) return Symbol{d.text};
        if (d.kind == Sexp::Kind::kList && d.children.empty()) return Unspecified{};
        fail(s, "only quoted symbols are supported (as in (Type 'ConceptNode))");
      }
      case Sexp::Kind::kSymbol: {
        if (SVal* v = env->find(s.text)) return *v;
        if (s.text == "*unspecified*" || s.text == "#t" || s.text == "#f") return Unspecified{};
        fail(s, "unbound name '" + s.text + "'");
      }
      case Sexp::Kind::kList: break;
    }
    if (s.children.empty()) fail(s, "empty form '()'");
    const Sexp& head = s.children[0];
    if (head.kind != Sexp::Kind::kSymbol) fail(head, "a form must start with a name");
    const std::string& h = head.text;

    if (h == "define" || h == "define-public") return eval_define(s, env);
    if (h == "use-modules") return Unspecified{};
    if (h == "let" || h == "let*") return eval_let(s, env, h == "let*");
    if (h == "lambda") {
      if (s.children.size() < 3) fail(s, "lambda needs a parameter list and a body: (lambda (x) ...)");
      return make_closure(s, s.children[1], 2, env, "lambda");
    }
    if (h == "begin") return eval_body(s, 1, env);
    if (h == "set!") {
      if (s.children.size() != 3 || s.children[1].kind != Sexp::Kind::kSymbol) fail(s, "set! needs a name and a value");
      SVal* slot = env->find(s.children[1].text);
      if (slot == nullptr) fail(s.children[1], "set! of unbound name '" + s.children[1].text + "'");
      *slot = eval(s.children[2], env);
      return Unspecified{};
    }
    if (h == "stv") return eval_stv(s, env);
    if (h == "cog-execute!" || h == "cog-evaluate!") return eval_execute(s, env, h == "cog-evaluate!");
    if (SVal* v = env->find(h)) {
      if (auto* c = std::get_if<std::shared_ptr<Closure>>(v)) return call(s, **c, env);
      fail(head, "'" + h + "' is " + describe(*v) + ", not a function");
    }
    if (auto p = primitives.find(h); p != primitives.end()) return call_primitive(s, p->second, env);
    if (auto type = TypeRegistry::instance().find(h)) return construct(s, *type, env);
    if (!h.empty() && std::isupper(static_cast<unsigned char>(h[0]))) {
      fail(head, "unknown atom type '" + h + "'; did you mean '" + TypeRegistry::instance().nearest(h) + "'?");
    }
    fail(head, "unsupported Scheme form '" + h + "'");
  }

  SVal eval_body(const Sexp& s, std::size_t from, const EnvPtr& env) {
    SVal last = Unspecified{};
    for (std::size_t i = from; i < s.children.size(); ++i) last = eval(s.children[i], env);
    return last;
  }

  SVal make_closure(const Sexp& s, const Sexp& params, std::size_t body_from, const EnvPtr& env, std::string name) {
    auto c = std::make_shared<Closure>();
    c->name = std::move(name);
    if (params.kind != Sexp::Kind::kList) fail(params, "a parameter list must be a list of names");
    for (const Sexp& p : params.children) {
      if (p.kind != Sexp::Kind::kSymbol || p.text == ".") fail(p, "parameters must be plain names");
      c->params.push_back(p.text);
    }
    for (std::size_t i = body_from; i < s.children.size(); ++i) c->body.push_back(&s.children[i]);
    if (c->body.empty()) fail(s, "function '" + c->name + "' has no body");
    c->env = env;
    return c;
  }

  SVal eval_define(const Sexp& s, const EnvPtr& env) {
    if (s.children.size() < 3) fail(s, "define needs a name and a value");
    const Sexp& target = s.children[1];
    if (target.kind == Sexp::Kind::kSymbol) {
      if (s.children.size() != 3) fail(s, "define of a name takes one value");
      env->vars[target.text] = eval(s.children[2], env);
      return Unspecified{};
    }
    if (target.kind == Sexp::Kind::kList && !target.children.empty() &&
        target.children[0].kind == Sexp::Kind::kSymbol) {
      Sexp params;
      params.kind = Sexp::Kind::kList;
      params.line = target.line;
      params.column = target.column;
      params.children.assign(target.children.begin() + 1, target.children.end());
      // The closure keeps pointers into `s`; the parameter list is copied.
      SVal c = make_closure(s, params, 2, env, target.children[0].text);
      env->vars[target.children[0].text] = c;
      return Unspecified{};
    }
    fail(target, "define needs a name or (name parameters...)");
  }

  SVal eval_let(const Sexp& s, const EnvPtr& env, bool sequential) {
    if (s.children.size() < 3 || s.children[1].kind != Sexp::Kind::kList) fail(s, "let needs bindings and a body");
    EnvPtr inner = make_env(env);
    for (const Sexp& b : s.children[1].children) {
      if (b.kind != Sexp::Kind::kList || b.children.size() != 2 || b.children[0].kind != Sexp::Kind::kSymbol) {
        fail(b, "a let binding is (name value)");
      }
      inner->vars[b.children[0].text] = eval(b.children[1], sequential ? inner : env);
    }
    return eval_body(s, 2, inner);
  }

  SVal call(const Sexp& s, const Closure& c, const EnvPtr& env) {
    if (s.children.size() - 1 != c.params.size()) {
      fail(s, "'" + c.name + "' takes " + std::to_string(c.params.size()) + " argument(s), given " +
                  std::to_string(s.children.size() - 1));
    }
    if (call_depth > 500) fail(s, "calls nested deeper than 500 levels (runaway recursion?)");
    EnvPtr frame = make_env(c.env);
    for (std::size_t i = 0; i < c.params.size(); ++i) frame->vars[c.params[i]] = eval(s.children[i + 1], env);
    ++call_depth;
    SVal last = Unspecified{};
    for (const Sexp* b : c.body) last = eval(*b, frame);
    --call_depth;
    return last;
  }

  double number_arg(const Sexp& s, const EnvPtr& env) {
    SVal v = eval(s, env);
    if (auto* d = std::get_if<double>(&v)) return *d;
    fail(s, "expected a number, got " + describe(v));
  }

  SVal eval_stv(const Sexp& s, const EnvPtr& env) {
    if (s.children.size() != 3) fail(s, "stv takes a strength and a confidence");
    TruthValue tv{number_arg(s.children[1], env), number_arg(s.children[2], env)};
    if (!(tv.strength >= 0 && tv.strength <= 1 && tv.confidence >= 0 && tv.confidence <= 1)) {  // NaN too
      fail(s, "stv values must lie between 0 and 1");
    }
    return tv;
  }

  Handle atom_arg(const Sexp& s, const SVal& v) {
    if (auto* val = std::get_if<Value>(&v); val != nullptr && val->is_atom()) return val->atom;
    fail(s, "expected an atom, got " + describe(v));
  }

  SVal call_primitive(const Sexp& s, const Primitive& p, const EnvPtr& env) {
    std::vector<Value> args;
    for (std::size_t i = 1; i < s.children.size(); ++i) {
      SVal v = eval(s.children[i], env);
      if (auto* val = std::get_if<Value>(&v)) {
        args.push_back(std::move(*val));
      } else if (auto* tv = std::get_if<TruthValue>(&v)) {
        args.push_back(Value::truth(*tv));
      } else if (auto* str = std::get_if<std::string>(&v)) {
        args.push_back(Value::string_value({*str}));
      } else if (auto* sym = std::get_if<Symbol>(&v)) {
        args.push_back(Value::string_value({sym->name}));
      } else if (auto* d = std::get_if<double>(&v)) {
        args.push_back(Value::float_value({*d}));
      } else if (std::holds_alternative<Unspecified>(v)) {
        args.push_back(Value::none());
      } else {
        fail(s.children[i], "'" + s.children[0].text + "' cannot take " + describe(v));
      }
    }
    Result<Value> r = [&]() -> Result<Value> {
      try {
        return p(space, args);
      } catch (const atomspace::AtomSpaceError& e) {
        return Error{e.what()};
      }
    }();
    if (!r) fail(s, s.children[0].text + ": " + r.error().message);
    return r.value();
  }

  // FloatValue, StringValue, LinkValue and the procedures on atoms' values
  // and on atoms' removal, as OpenCog's (opencog) module has them.
  void define_value_procedures() {
    using Args = std::span<const Value>;
    auto arity = [](Args a, std::size_t lo, std::size_t hi, const char* usage) -> Status {
      if (a.size() < lo || a.size() > hi) return Error{std::string("usage: ") + usage};
      return Ok{};
    };
    auto atom = [](const Value& v, const char* what) -> Result<Handle> {
      if (!v.is_atom()) return Error{std::string(what) + " must be an atom"};
      return v.atom;
    };
    primitives["FloatValue"] = [](AtomSpace&, Args a) -> Result<Value> {
      std::vector<double> f;
      for (const Value& v : a) {
        if (v.kind != Value::Kind::kFloatValue) return Error{"a FloatValue holds numbers"};
        f.insert(f.end(), v.floats.begin(), v.floats.end());
      }
      return Value::float_value(std::move(f));
    };
    primitives["StringValue"] = [](AtomSpace&, Args a) -> Result<Value> {
      std::vector<std::string> str;
      for (const Value& v : a) {
        if (v.kind != Value::Kind::kStringValue) return Error{"a StringValue holds strings"};
        str.insert(str.end(), v.strings.begin(), v.strings.end());
      }
      return Value::string_value(std::move(str));
    };
    primitives["LinkValue"] = [](AtomSpace&, Args a) -> Result<Value> {
      std::vector<Handle> items;
      for (const Value& v : a) {
        if (!v.is_atom()) return Error{"this LinkValue holds atoms only"};
        items.push_back(v.atom);
      }
      return Value::link_value(std::move(items));
    };
    primitives["cog-set-value!"] = [=](AtomSpace& sp, Args a) -> Result<Value> {
      if (Status st = arity(a, 3, 3, "(cog-set-value! ATOM KEY VALUE)"); !st) return st.error();
      auto h = atom(a[0], "ATOM");
      auto key = atom(a[1], "KEY");
      if (!h) return h.error();
      if (!key) return key.error();
      if (a[2].kind != Value::Kind::kNone && !a[2].storable()) {
        return Error{"VALUE must be a FloatValue, StringValue, LinkValue or truth value"};
      }
      sp.set_value(h.value(), key.value(), a[2]);
      return Value::of(h.value());
    };
    primitives["cog-value"] = [=](AtomSpace& sp, Args a) -> Result<Value> {
      if (Status st = arity(a, 2, 2, "(cog-value ATOM KEY)"); !st) return st.error();
      auto h = atom(a[0], "ATOM");
      auto key = atom(a[1], "KEY");
      if (!h) return h.error();
      if (!key) return key.error();
      return sp.value(h.value(), key.value());
    };
    primitives["cog-keys"] = [=](AtomSpace& sp, Args a) -> Result<Value> {
      if (Status st = arity(a, 1, 1, "(cog-keys ATOM)"); !st) return st.error();
      auto h = atom(a[0], "ATOM");
      if (!h) return h.error();
      return Value::link_value(sp.keys(h.value()));
    };
    for (const char* name : {"cog-delete!", "cog-extract!", "cog-delete-recursive!", "cog-extract-recursive!"}) {
      const bool recursive = std::string_view(name).find("recursive") != std::string_view::npos;
      const std::string usage = std::string("(") + name + " ATOM)";
      primitives[name] = [=](AtomSpace& sp, Args a) -> Result<Value> {
        if (Status st = arity(a, 1, 1, usage.c_str()); !st) return st.error();
        auto h = atom(a[0], "ATOM");
        if (!h) return h.error();
        // As OpenCog: #t when removed, #f when absent or still held by links.
        return Value::truth(sp.remove(h.value(), recursive) ? TruthValue::true_tv() : TruthValue::false_tv());
      };
    }
  }

  SVal eval_execute(const Sexp& s, const EnvPtr& env, bool evaluate) {
    if (s.children.size() != 2) fail(s, s.children[0].text + " takes one atom");
    Handle h = atom_arg(s.children[1], eval(s.children[1], env));
    if (!executor) fail(s, "no executor is available to run " + s.children[0].text);
    Result<Value> r = executor(space, h, evaluate);
    if (!r) fail(s, r.error().message);
    return r.value();
  }

  SVal construct(const Sexp& s, Type type, const EnvPtr& env) {
    const auto& reg = TypeRegistry::instance();
    std::optional<TruthValue> tv;
    Handle h;
    try {
      if (reg.is_node(type)) {
        std::optional<std::string> name;
        for (std::size_t i = 1; i < s.children.size(); ++i) {
          SVal v = eval(s.children[i], env);
          if (auto* t = std::get_if<TruthValue>(&v)) {
            tv = *t;
            continue;
          }
          if (name) fail(s.children[i], reg.name(type) + " takes one name");
          if (auto* str = std::get_if<std::string>(&v)) {
            name = *str;
          } else if (auto* sym = std::get_if<Symbol>(&v)) {
            name = sym->name;
          } else if (auto* d = std::get_if<double>(&v)) {
            name = format_number(*d);
          } else {
            fail(s.children[i], reg.name(type) + " needs a name (a string), got " + describe(v));
          }
          if (type == types::kNumberNode && !std::holds_alternative<double>(v)) {
            double d = 0;
            auto res = std::from_chars(name->data(), name->data() + name->size(), d);
            if (res.ec != std::errc() || res.ptr != name->data() + name->size()) {
              fail(s.children[i], "NumberNode needs a number, got \"" + *name + "\"");
            }
            name = format_number(d);
          }
          if (type == types::kTypeNode && !reg.find(*name)) {
            fail(s.children[i], "unknown atom type '" + *name + "' in TypeNode; did you mean '" + reg.nearest(*name) + "'?");
          }
        }
        if (!name) fail(s, reg.name(type) + " needs a name");
        h = space.add_node(type, *name);
      } else {
        if (type == types::kAtom || type == types::kLink) fail(s, "'" + reg.name(type) + "' is abstract");
        std::vector<Handle> out;
        for (std::size_t i = 1; i < s.children.size(); ++i) {
          SVal v = eval(s.children[i], env);
          if (auto* t = std::get_if<TruthValue>(&v)) {
            tv = *t;
            continue;
          }
          out.push_back(atom_arg(s.children[i], v));
        }
        h = space.add_link(type, std::move(out));
        if (h && canonicalizer) h = canonicalizer(space, h);
      }
    } catch (const atomspace::AtomSpaceError& e) {
      fail(s, e.what());
    }
    if (!h) return Unspecified{};
    if (tv) space.set_tv(h, *tv);
    return Value::of(h);
  }
};

Evaluator::Evaluator(AtomSpace& space, CogExecute executor)
    : impl_(std::make_unique<Impl>(space, std::move(executor))) {}
Evaluator::~Evaluator() = default;

Status Evaluator::load_file(const std::string& path) {
  Result<std::string> text = read_file(path);
  if (!text) return text.error();
  return load_string(text.value(), path);
}

Status Evaluator::load_string(std::string_view text, const std::string& name) {
  Result<Value> r = eval_string(text, name);
  if (!r) return r.error();
  return Ok{};
}

Result<Value> Evaluator::eval_string(std::string_view text, const std::string& name) {
  SexpReader reader(text, name);
  Value last;
  try {
    for (;;) {
      if (Status st = reader.skip_space(); !st) return st.error();
      if (reader.at_end()) break;
      // Plain atoms (most of any data file) are built straight from the text.
      std::size_t end = 0;
      std::optional<TruthValue> unused;
      Handle fast = impl_->fast_atom(text, reader.offset(), end, unused, 0);
      if (fast) {
        reader.skip_to(end);
        last = Value::of(fast);
        if (top_sink_) top_sink_(fast);
        continue;
      }
      Result<Sexp> form = reader.next();
      if (!form) return form.error();
      impl_->programs.push_back(std::make_unique<Sexp>(std::move(form.value())));
      const Sexp& f = *impl_->programs.back();
      SVal v = impl_->eval(f, impl_->global);
      last = std::holds_alternative<Value>(v) ? std::get<Value>(v) : Value::none();
      if (auto* tv = std::get_if<TruthValue>(&v)) last = Value::truth(*tv);
      bool executes = f.head() == "cog-execute!" || f.head() == "cog-evaluate!";
      if (sink_ && executes) sink_(last);
      if (top_sink_ && !executes && last.is_atom()) top_sink_(last.atom);
    }
  } catch (const EvalError& e) {
    return Error{e.message, name, e.line, e.column};
  }
  return last;
}

Result<Value> Evaluator::eval_form(const Sexp& form, const std::string& name) {
  impl_->programs.push_back(std::make_unique<Sexp>(form));
  try {
    SVal v = impl_->eval(*impl_->programs.back(), impl_->global);
    if (auto* val = std::get_if<Value>(&v)) return *val;
    if (auto* tv = std::get_if<TruthValue>(&v)) return Value::truth(*tv);
    return Value::none();
  } catch (const EvalError& e) {
    return Error{e.message, name, e.line, e.column};
  }
}

void Evaluator::set_canonicalizer(Canonicalizer c) { impl_->canonicalizer = std::move(c); }

void Evaluator::define_primitive(const std::string& name, Primitive p) { impl_->primitives[name] = std::move(p); }

Handle Evaluator::lookup_atom(const std::string& name) const {
  auto it = impl_->global->vars.find(name);
  if (it == impl_->global->vars.end()) return Handle();
  const auto* v = std::get_if<Value>(&it->second);
  return v != nullptr && v->is_atom() ? v->atom : Handle();
}

}  // namespace atomplan::atomese
