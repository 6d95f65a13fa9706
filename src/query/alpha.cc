#include "query/alpha.h"

#include <algorithm>
#include <vector>

#include "atomspace/types.h"
#include "query/executor.h"
#include "query/pattern.h"

namespace atomplan::query {
namespace {

namespace types = atomspace::types;
using atomspace::Type;

bool binds_variables(Type t) {
  return t == types::kGetLink || t == types::kBindLink || t == types::kQueryLink || t == types::kMeetLink ||
         t == types::kPutLink || t == types::kLambdaLink || t == types::kSatisfactionLink;
}

bool is_declaration(const AtomView& v, Handle h) {
  Type t = v.type(h);
  return t == types::kVariableList || t == types::kVariableSet || t == types::kTypedVariableLink ||
         t == types::kVariableNode || t == types::kGlobNode;
}

void append(const AtomView& v, Handle h, const std::vector<Handle>& vars, std::string& out) {
  if (v.is_node(h)) {
    auto at = std::find(vars.begin(), vars.end(), h);
    if (at != vars.end()) {
      out += "$" + std::to_string(at - vars.begin());
      return;
    }
    std::string_view name = v.name(h);
    out += std::to_string(v.type(h)) + ":" + std::to_string(name.size()) + ":";
    out += name;
    return;
  }
  std::vector<std::string> members;
  for (Handle o : v.outgoing(h)) {
    std::string m;
    append(v, o, vars, m);
    members.push_back(std::move(m));
  }
  if (atomspace::TypeRegistry::instance().is_unordered(v.type(h))) std::sort(members.begin(), members.end());
  out += "(" + std::to_string(v.type(h));
  for (const std::string& m : members) out += " " + m;
  out += ")";
}

}  // namespace

std::optional<std::string> alpha_key(const AtomView& view, Handle h) {
  if (view.is_node(h) || !binds_variables(view.type(h))) return std::nullopt;
  auto out = view.outgoing(h);
  if (out.empty()) return std::nullopt;
  const bool declared = out.size() > 1 && is_declaration(view, out[0]);
  Handle decl = declared ? out[0] : Handle();
  std::vector<Handle> terms(out.begin() + (declared ? 1 : 0), out.end());
  if (terms.empty()) return std::nullopt;
  Result<Pattern> vars = Pattern::variables_only(view, decl, terms[0], std::span<const Handle>(terms).subspan(1));
  if (!vars) return std::nullopt;
  std::vector<Handle> order;
  for (const Variable& var : vars->variables()) order.push_back(var.atom);
  std::string key;
  append(view, h, order, key);
  return key;
}

Handle AlphaIndex::representative(AtomSpace& space, Handle h) {
  std::optional<std::string> key = alpha_key(space, h);
  if (!key) return h;
  auto [it, fresh] = first_.try_emplace(*key, h);
  if (fresh || it->second == h) return h;
  if (!space.contains(it->second)) {
    it->second = h;
    return h;
  }
  if (space.incoming(h).empty()) space.remove(h, false);
  return it->second;
}

std::function<Handle(AtomSpace&, Handle)> alpha_representatives() {
  auto index = std::make_shared<AlphaIndex>();
  return [index](AtomSpace& space, Handle h) { return index->representative(space, h); };
}

}  // namespace atomplan::query
