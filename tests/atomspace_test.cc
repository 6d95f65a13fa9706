#include "atomspace/atomspace.h"

#include <gtest/gtest.h>

namespace atomplan::atomspace {
namespace {

using namespace types;

TEST(Types, LongAndShortNamesAndHierarchy) {
  const auto& reg = TypeRegistry::instance();
  EXPECT_EQ(reg.find("ConceptNode"), reg.find("Concept"));
  EXPECT_EQ(*reg.find("List"), kListLink);
  EXPECT_EQ(*reg.find("TypedVariable"), kTypedVariableLink);
  EXPECT_EQ(*reg.find("VariableList"), kVariableList);
  EXPECT_FALSE(reg.find("Concpet").has_value());
  EXPECT_EQ(reg.nearest("Concpet"), "ConceptNode");
  EXPECT_EQ(reg.nearest("EvalutionLink"), "EvaluationLink");
  EXPECT_TRUE(reg.is_a(kBindLink, kQueryLink));
  EXPECT_TRUE(reg.is_a(kDefinedSchemaNode, kSchemaNode));
  EXPECT_TRUE(reg.is_a(kConceptNode, kNode));
  EXPECT_FALSE(reg.is_a(kConceptNode, kLink));
  EXPECT_TRUE(reg.is_node(kNumberNode));
  EXPECT_TRUE(reg.is_link(kSetLink));
  for (Type t : {kSetLink, kAndLink, kOrLink, kNotLink, kPresentLink, kEqualLink, kIdenticalLink, kVariableSet}) {
    EXPECT_TRUE(reg.is_unordered(t)) << reg.name(t);
  }
  for (Type t : {kListLink, kEvaluationLink, kVariableList, kInheritanceLink}) {
    EXPECT_FALSE(reg.is_unordered(t)) << reg.name(t);
  }
}

TEST(AtomSpace, AtomsAreUniqueByContent) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  Handle a2 = as.add_node(kConceptNode, "A");
  Handle pa = as.add_node(kPredicateNode, "A");
  EXPECT_EQ(a, a2);
  EXPECT_NE(a, pa);
  Handle b = as.add_node(kConceptNode, "B");
  Handle l1 = as.add_link(kListLink, {a, b});
  Handle l2 = as.add_link(kListLink, {a, b});
  Handle l3 = as.add_link(kListLink, {b, a});
  EXPECT_EQ(l1, l2);
  EXPECT_NE(l1, l3);
  EXPECT_EQ(as.size(), 5u);
}

TEST(AtomSpace, UnorderedLinksIgnoreMemberOrder) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  Handle b = as.add_node(kConceptNode, "B");
  Handle c = as.add_node(kConceptNode, "C");
  EXPECT_EQ(as.add_link(kSetLink, {a, b, c}), as.add_link(kSetLink, {c, a, b}));
  EXPECT_EQ(as.add_link(kAndLink, {b, a}), as.add_link(kAndLink, {a, b}));
  EXPECT_NE(as.add_link(kListLink, {b, a}), as.add_link(kListLink, {a, b}));
  // The canonical order is by content, not by creation: another space that
  // creates the atoms in another order stores the same order.
  Handle s = as.add_link(kSetLink, {c, b, a});
  AtomSpace other;
  Handle c2 = other.add_node(kConceptNode, "C");
  Handle a2 = other.add_node(kConceptNode, "A");
  Handle b2 = other.add_node(kConceptNode, "B");
  auto out2 = other.outgoing(other.add_link(kSetLink, {a2, b2, c2}));
  auto out = as.outgoing(s);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(as.name(out[i]), other.name(out2[i]));
  EXPECT_EQ(as.table().content_hash(s), other.table().content_hash(other.find_link(kSetLink, {c2, b2, a2})));
}

TEST(AtomSpace, IncomingSetsAndTypeIndex) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  Handle b = as.add_node(kConceptNode, "B");
  Handle on = as.add_node(kPredicateNode, "on");
  Handle l = as.add_link(kListLink, {a, b});
  Handle e = as.add_link(kEvaluationLink, {on, l});
  Handle same = as.add_link(kListLink, {a, a});
  EXPECT_EQ(as.incoming(a), (std::vector<Handle>{same, l}));  // newest first; a link holding A twice counts once
  EXPECT_EQ(as.incoming(l), std::vector<Handle>{e});
  EXPECT_EQ(as.incoming_by_type(a, kEvaluationLink), std::vector<Handle>{});
  EXPECT_EQ(as.of_type(kConceptNode), (std::vector<Handle>{a, b}));
  EXPECT_EQ(as.of_type(kNode, true), (std::vector<Handle>{a, b, on}));
  EXPECT_EQ(as.find_link(kListLink, {a, b}), l);
  EXPECT_FALSE(as.find_link(kListLink, {b, a}).valid());
  // A member that is no atom (a name never added): no such link, no crash.
  EXPECT_FALSE(as.find_link(kListLink, {a, as.find_node(kConceptNode, "absent")}).valid());
}

TEST(AtomSpace, RemovalRefusedWhileIncomingUnlessRecursive) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  Handle b = as.add_node(kConceptNode, "B");
  Handle l = as.add_link(kListLink, {a, b});
  Handle e = as.add_link(kEvaluationLink, {as.add_node(kPredicateNode, "p"), l});
  EXPECT_FALSE(as.remove(a));
  EXPECT_TRUE(as.contains(a));
  EXPECT_TRUE(as.remove(a, true));
  EXPECT_FALSE(as.contains(a));
  EXPECT_FALSE(as.contains(l));
  EXPECT_FALSE(as.contains(e));
  EXPECT_TRUE(as.contains(b));
  EXPECT_TRUE(as.incoming(b).empty());
  EXPECT_FALSE(as.remove(a));
  // Adding it again brings the same handle back.
  EXPECT_EQ(as.add_node(kConceptNode, "A"), a);
}

TEST(AtomSpace, StateLinkKeepsOneStatePerKey) {
  AtomSpace as;
  Handle key = as.add_node(kAnchorNode, "light");
  Handle on = as.add_node(kConceptNode, "on");
  Handle off = as.add_node(kConceptNode, "off");
  Handle s1 = as.add_link(kStateLink, {key, on});
  Handle s2 = as.add_link(kStateLink, {key, off});
  EXPECT_FALSE(as.contains(s1));
  EXPECT_TRUE(as.contains(s2));
  // A StateLink with a variable is a pattern, not a state: it replaces nothing.
  Handle var = as.add_node(kVariableNode, "$x");
  Handle pat = as.add_link(kStateLink, {key, var});
  EXPECT_TRUE(as.contains(pat));
  EXPECT_TRUE(as.contains(s2));
}

TEST(AtomSpace, DefineLinkDefinesOnce) {
  AtomSpace as;
  Handle name = as.add_node(kDefinedSchemaNode, "pick");
  Handle body1 = as.add_node(kConceptNode, "one");
  Handle body2 = as.add_node(kConceptNode, "two");
  as.add_link(kDefineLink, {name, body1});
  EXPECT_EQ(as.definition(name), body1);
  EXPECT_NO_THROW(as.add_link(kDefineLink, {name, body1}));
  EXPECT_THROW(as.add_link(kDefineLink, {name, body2}), AtomSpaceError);
  EXPECT_EQ(as.definition(name), body1);
}

TEST(AtomSpace, ClosedDeleteLinkDeletesAtOnce) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  Handle b = as.add_node(kConceptNode, "B");
  Handle inh = as.add_link(kInheritanceLink, {a, b});
  Handle d = as.add_link(kDeleteLink, {inh});
  EXPECT_FALSE(d.valid());
  EXPECT_FALSE(as.contains(inh));
  EXPECT_TRUE(as.contains(a));
  // With a variable it is a pattern, kept as an atom.
  Handle x = as.add_node(kVariableNode, "$x");
  Handle dv = as.add_link(kDeleteLink, {as.add_link(kInheritanceLink, {x, b})});
  EXPECT_TRUE(dv.valid());
  EXPECT_TRUE(as.contains(dv));
}

TEST(AtomSpace, TruthValuesDefaultLikeOpenCog) {
  AtomSpace as;
  Handle a = as.add_node(kConceptNode, "A");
  EXPECT_EQ(as.tv(a), TruthValue::default_tv());
  EXPECT_TRUE(as.tv(a).is_default());
  as.set_tv(a, {0.5, 0.9});
  EXPECT_EQ(as.tv(a), (TruthValue{0.5, 0.9}));
}

TEST(Frames, SeeParentAddOwnHideWithoutChangingParent) {
  auto root = std::make_shared<AtomSpace>();
  Handle a = root->add_node(kConceptNode, "A");
  Handle b = root->add_node(kConceptNode, "B");
  Handle ab = root->add_link(kListLink, {a, b});
  root->set_tv(a, {0.8, 0.5});

  auto frame = AtomSpace::make_frame(root);
  EXPECT_TRUE(frame->is_frame());
  EXPECT_TRUE(frame->contains(a));
  EXPECT_TRUE(frame->contains(ab));
  EXPECT_EQ(frame->tv(a), (TruthValue{0.8, 0.5}));

  Handle c = frame->add_node(kConceptNode, "C");
  Handle ac = frame->add_link(kListLink, {a, c});
  EXPECT_TRUE(frame->contains(c));
  EXPECT_FALSE(root->contains(c));
  EXPECT_FALSE(root->contains(ac));
  EXPECT_EQ(frame->incoming(a), (std::vector<Handle>{ac, ab}));  // newest first
  EXPECT_EQ(root->incoming(a), std::vector<Handle>{ab});

  EXPECT_TRUE(frame->remove(ab));
  EXPECT_FALSE(frame->contains(ab));
  EXPECT_TRUE(root->contains(ab));
  frame->set_tv(a, {0.1, 0.1});
  EXPECT_EQ(root->tv(a), (TruthValue{0.8, 0.5}));
  EXPECT_EQ(frame->size(), root->size() + 2 - 1);

  // A frame of a frame sees through both.
  auto grandchild = AtomSpace::make_frame(frame);
  EXPECT_TRUE(grandchild->contains(c));
  EXPECT_FALSE(grandchild->contains(ab));
  EXPECT_EQ(grandchild->add_link(kListLink, {a, b}), ab);  // re-adding un-hides in this frame only
  EXPECT_TRUE(grandchild->contains(ab));
  EXPECT_FALSE(frame->contains(ab));
}

TEST(Frames, CreationDoesNotCopyTheParent) {
  auto root = std::make_shared<AtomSpace>();
  for (int i = 0; i < 1000; ++i) root->add_node(kConceptNode, "n" + std::to_string(i));
  auto frame = AtomSpace::make_frame(root);
  EXPECT_EQ(frame->size(), 1000u);
  EXPECT_EQ(&frame->table(), &root->table());  // one shared table, nothing copied
}

}  // namespace
}  // namespace atomplan::atomspace
