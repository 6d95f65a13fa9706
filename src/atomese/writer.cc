#include "atomese/writer.h"

#include <charconv>
#include <cmath>

namespace atomplan::atomese {

using atomspace::AtomSpace;
using atomspace::AtomView;
using atomspace::Handle;
using atomspace::TruthValue;
using atomspace::Value;

std::string quote_string(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    switch (c) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\n': r += "\\n"; break;
      case '\t': r += "\\t"; break;
      default: r.push_back(c);
    }
  }
  r.push_back('"');
  return r;
}

std::string format_number(double d) {
  if (d == std::floor(d) && std::fabs(d) < 1e15) {
    return std::to_string(static_cast<long long>(d));
  }
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, res.ptr);
}

namespace {

std::string tv_suffix(const AtomSpace* tvs, Handle h) {
  if (tvs == nullptr) return "";
  TruthValue tv = tvs->tv(h);
  if (tv.is_default()) return "";
  return " (stv " + format_number(tv.strength) + " " + format_number(tv.confidence) + ")";
}

void write(const AtomView& v, Handle h, const AtomSpace* tvs, int indent, std::string& out) {
  out.append(static_cast<std::size_t>(indent), ' ');
  out += "(" + atomspace::type_name(v.type(h));
  if (v.is_node(h)) {
    out += " " + quote_string(v.name(h)) + tv_suffix(tvs, h) + ")";
    return;
  }
  out += tv_suffix(tvs, h);
  for (Handle o : v.outgoing(h)) {
    out += "\n";
    write(v, o, tvs, indent + 2, out);
  }
  out += ")";
}

}  // namespace

std::string write_atom(const AtomView& view, Handle h, const AtomSpace* tvs, int indent) {
  std::string out;
  write(view, h, tvs, indent, out);
  return out;
}

std::string write_compact(const AtomView& view, Handle h) {
  if (view.is_node(h)) return "(" + atomspace::type_name(view.type(h)) + " " + quote_string(view.name(h)) + ")";
  std::string out = "(" + atomspace::type_name(view.type(h));
  for (Handle o : view.outgoing(h)) out += " " + write_compact(view, o);
  return out + ")";
}

std::string write_value(const AtomView& view, const Value& v, const AtomSpace* tvs) {
  auto link_value = [&](const std::vector<Handle>& items, int indent) {
    std::string out = std::string(static_cast<std::size_t>(indent), ' ') + "(LinkValue";
    for (Handle h : items) out += "\n" + write_atom(view, h, tvs, indent + 2);
    return out + ")";
  };
  switch (v.kind) {
    case Value::Kind::kNone: return "#f";
    case Value::Kind::kAtom: return write_atom(view, v.atom, tvs);
    case Value::Kind::kTruthValue:
      return "(stv " + format_number(v.tv.strength) + " " + format_number(v.tv.confidence) + ")";
    case Value::Kind::kLinkValue: return link_value(v.items, 0);
    case Value::Kind::kFloatValue: {
      std::string out = "(FloatValue";
      for (double d : v.floats) out += " " + format_number(d);
      return out + ")";
    }
    case Value::Kind::kStringValue: {
      std::string out = "(StringValue";
      for (const std::string& str : v.strings) out += " " + quote_string(str);
      return out + ")";
    }
    case Value::Kind::kQueueValue: {
      std::string out = "(QueueValue";
      for (Handle h : v.items) out += "\n" + write_atom(view, h, tvs, 2);
      for (const std::vector<Handle>& row : v.rows) out += "\n" + link_value(row, 2);
      return out + ")";
    }
  }
  return "";
}

std::string write_space(const AtomSpace& space) {
  std::string out;
  for (Handle h : space.atoms()) {
    bool top = true;
    space.for_each_incoming(h, [&](Handle) { top = false; });
    if (!top) continue;
    out += write_atom(space, h, &space) + "\n";
  }
  return out;
}

}  // namespace atomplan::atomese
