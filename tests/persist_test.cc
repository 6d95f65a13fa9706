// The persistent knowledge base: the store on SQLite and on a real
// PostgreSQL server (started by the test on loopback), and OpenCog's storage
// verbs in Atomese.
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "atomese/writer.h"
#include "facts/fact.h"
#include "persist/belief.h"
#include "persist/lessons.h"
#include "persist/store.h"
#include "persist/verbs.h"
#include "planner/task/validate.h"
#include "test_util.h"

namespace atomplan {
namespace {

namespace fs = std::filesystem;
using atomspace::AtomSpace;
using atomspace::Handle;
using persist::Store;
using testing::Kb;

// A folder of its own for each test, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "atomplan-persist-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
  std::string url(const std::string& name = "kb.db") const { return "sqlite://" + (path / name).string(); }
};

// Every atom of the space with its truth value and values, as text: two
// spaces hold the same knowledge when these are equal.
std::set<std::string> contents(const AtomSpace& s) {
  std::set<std::string> r;
  for (Handle h : s.atoms()) {
    std::string line = atomese::write_compact(s, h);
    if (!s.tv(h).is_default()) line += " tv " + atomese::format_number(s.tv(h).strength) + " " +
                                       atomese::format_number(s.tv(h).confidence);
    for (Handle k : s.keys(h)) {
      line += " [" + atomese::write_compact(s, k) + " = " + atomese::write_value(s, s.value(h, k)) + "]";
    }
    r.insert(line);
  }
  return r;
}

constexpr const char* kFacts = R"scm(
(EvaluationLink (stv 0.8 0.9) (PredicateNode "on") (ListLink (ConceptNode "SnapRing1") (ConceptNode "SnapRing2")))
(EvaluationLink (PredicateNode "clear") (ListLink (ConceptNode "SnapRing1")))
(SetLink (ConceptNode "b") (ConceptNode "a") (ConceptNode "c"))
(InheritanceLink (ConceptNode "SnapRing1") (ConceptNode "movable"))
(cog-set-value! (ConceptNode "SnapRing1") (PredicateNode "weight") (FloatValue 0.25 3))
(cog-set-value! (ConceptNode "SnapRing1") (PredicateNode "said") (StringValue "it is on \"SnapRing2\"" "ok"))
(cog-set-value! (ConceptNode "SnapRing2") (PredicateNode "near") (LinkValue (ConceptNode "Bin") (NumberNode 3)))
(cog-set-value! (ConceptNode "SnapRing2") (PredicateNode "belief") (stv 0.5 0.5))
)scm";

// The same checks on either backend.
void round_trip(const std::string& url) {
  Kb a;
  a.load(kFacts);
  auto store = Store::open(url);
  ASSERT_TRUE(store) << store.error().message;
  auto n = store.value()->store_atomspace(a.space);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n.value(), a.space.size());
  auto stored = store.value()->size();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored.value(), a.space.size());
  // Stored once by content: a second store and another space's copy add nothing.
  ASSERT_TRUE(store.value()->store_atomspace(a.space));
  Kb other;
  other.load(R"((SetLink (ConceptNode "c") (ConceptNode "a") (ConceptNode "b")))");
  ASSERT_TRUE(store.value()->store_atomspace(other.space));
  EXPECT_EQ(store.value()->size().value(), a.space.size());

  // Another connection loads what the first stored, values and truth values too.
  auto again = Store::open(url);
  ASSERT_TRUE(again) << again.error().message;
  Kb b;
  auto loaded = again.value()->load_atomspace(b.space);
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(contents(b.space), contents(a.space));

  // The incoming set of one node, fetched into an empty space.
  Kb c;
  Handle ring = c.atom(R"((ConceptNode "SnapRing1"))");
  auto inc = again.value()->fetch_incoming_set(c.space, ring);
  ASSERT_TRUE(inc) << inc.error().message;
  EXPECT_EQ(inc.value(), 3U);  // two ListLinks and the InheritanceLink
  EXPECT_TRUE(c.space.find_link(atomspace::types::kInheritanceLink,
                                {ring, c.space.find_node(atomspace::types::kConceptNode, "movable")}));
  auto inh = again.value()->fetch_incoming_set(c.space, ring, atomspace::types::kListLink);
  ASSERT_TRUE(inh);
  EXPECT_EQ(inh.value(), 2U);

  // fetch-atom replaces the values in memory with the stored ones.
  Handle weight = c.atom(R"((PredicateNode "weight"))");
  c.space.set_value(ring, weight, atomspace::Value::float_value({9}));
  ASSERT_TRUE(again.value()->fetch_atom(c.space, ring).value());
  EXPECT_EQ(c.space.value(ring, weight).floats, (std::vector<double>{0.25, 3}));

  // Removal: refused while a stored link holds the atom, unless recursive.
  Handle movable = a.atom(R"((ConceptNode "movable"))");
  EXPECT_FALSE(store.value()->remove(a.space, movable, false).value());
  EXPECT_TRUE(store.value()->remove(a.space, movable, true).value());
  EXPECT_EQ(store.value()->size().value(), a.space.size() - 2);
  Kb d;
  ASSERT_TRUE(again.value()->load_atomspace(d.space));
  EXPECT_FALSE(d.space.find_node(atomspace::types::kConceptNode, "movable"));
}

TEST(Store, RoundTripOnSqlite) {
  TempDir dir;
  round_trip(dir.url());
}

TEST(Store, AStateLinkReplacesTheStoredOneOfItsKey) {
  TempDir dir;
  auto store = Store::open(dir.url());
  ASSERT_TRUE(store);
  Kb a;
  Handle s1 = a.atom(R"((StateLink (AnchorNode "hand") (ConceptNode "empty")))");
  ASSERT_TRUE(store.value()->store_atom(a.space, s1));
  Handle s2 = a.atom(R"((StateLink (AnchorNode "hand") (ConceptNode "SnapRing1")))");
  ASSERT_TRUE(store.value()->store_atom(a.space, s2));
  Kb b;
  ASSERT_TRUE(store.value()->load_atomspace(b.space));
  EXPECT_EQ(b.space.of_type(atomspace::types::kStateLink).size(), 1U);
  EXPECT_TRUE(b.space.find_node(atomspace::types::kConceptNode, "SnapRing1"));
}

TEST(Store, StoreValueStoresThatValueOnly) {
  TempDir dir;
  auto store = Store::open(dir.url());
  Kb a;
  a.load(R"((cog-set-value! (Concept "x") (Predicate "a") (FloatValue 1))
            (cog-set-value! (Concept "x") (Predicate "b") (FloatValue 2)))");
  Handle x = a.atom(R"((Concept "x"))");
  ASSERT_TRUE(store.value()->store_atom(a.space, x));
  a.load(R"((cog-set-value! (Concept "x") (Predicate "a") (FloatValue 10))
            (cog-set-value! (Concept "x") (Predicate "b") (FloatValue 20)))");
  ASSERT_TRUE(store.value()->store_value(a.space, x, a.atom(R"((Predicate "a"))")));
  Kb b;
  ASSERT_TRUE(store.value()->load_atomspace(b.space));
  EXPECT_EQ(b.value(R"((cog-value (Concept "x") (Predicate "a")))").floats, (std::vector<double>{10}));
  EXPECT_EQ(b.value(R"((cog-value (Concept "x") (Predicate "b")))").floats, (std::vector<double>{2}));
}

TEST(Store, OnlyTheAtomsOfATypeAreLoadedWhenAsked) {
  TempDir dir;
  Kb a;
  a.load(kFacts);
  auto store = Store::open(dir.url());
  ASSERT_TRUE(store.value()->store_atomspace(a.space));
  Kb b;
  ASSERT_TRUE(store.value()->load_atomspace(b.space, atomspace::types::kInheritanceLink));
  EXPECT_EQ(b.space.of_type(atomspace::types::kInheritanceLink).size(), 1U);
  EXPECT_TRUE(b.space.of_type(atomspace::types::kEvaluationLink).empty());
}

// Runs SQL on the file behind the store's back (a store edited by hand).
void poke(const TempDir& dir, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir.path / "kb.db").c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

TEST(Store, AStoreOfAnotherVersionIsRefused) {
  TempDir dir;
  ASSERT_TRUE(Store::open(dir.url()));
  poke(dir, "UPDATE atomplan_meta SET value = '99' WHERE key = 'version'");
  auto s = Store::open(dir.url());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("another version of atomplan (store version 99)"), std::string::npos)
      << s.error().message;
}

TEST(Store, ADatabaseThatIsNotAtomplansIsRefused) {
  TempDir dir;
  poke(dir, "CREATE TABLE customers(name TEXT)");
  auto s = Store::open(dir.url());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("is not atomplan's"), std::string::npos) << s.error().message;
  std::FILE* f = std::fopen((dir.path / "junk.db").c_str(), "w");
  std::fputs("this is not a database, just text that is long enough to be read as a header......", f);
  std::fclose(f);
  auto junk = Store::open(dir.url("junk.db"));
  ASSERT_FALSE(junk);
  EXPECT_NE(junk.error().message.find("not a database"), std::string::npos) << junk.error().message;
}

// A chain of links of any depth is read without recursion (a hand-edited
// store of 100,000 nested ListLinks once overflowed the stack).
TEST(Store, ADeepChainOfLinksIsRead) {
  TempDir dir;
  ASSERT_TRUE(Store::open(dir.url()));
  constexpr int kDepth = 100'000;
  std::string sql = "BEGIN; INSERT INTO atoms(id, type, body) VALUES (" + std::to_string(kDepth + 1000) +
                    ", 'ConceptNode', 'deepleaf');";
  for (int i = 0; i < kDepth; ++i) {
    const int id = 1000 + i;
    sql += "INSERT INTO atoms(id, type, body) VALUES (" + std::to_string(id) + ", 'ListLink', '" +
           std::to_string(id + 1) + "');INSERT INTO incoming(target, link) VALUES (" + std::to_string(id + 1) +
           ", " + std::to_string(id) + ");";
  }
  poke(dir, sql + "COMMIT;");
  auto store = Store::open(dir.url());
  ASSERT_TRUE(store) << store.error().message;
  atomspace::AtomSpace space;
  auto n = store.value()->load_atomspace(space);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n.value(), static_cast<std::size_t>(kDepth + 1));
  Handle leaf = space.find_node(atomspace::types::kConceptNode, "deepleaf");
  ASSERT_TRUE(leaf.valid());
  std::size_t depth = 0;
  for (Handle h = leaf; !space.incoming(h).empty(); h = space.incoming(h)[0]) ++depth;
  EXPECT_EQ(depth, static_cast<std::size_t>(kDepth));
}

TEST(Store, BadContentIsRefusedAndNothingIsRead) {
  for (const char* sql : {
           "INSERT INTO atoms(type, body) VALUES ('MysteryLink', '1')",
           "INSERT INTO atoms(type, body) VALUES ('ListLink', '1 999')",
           "INSERT INTO atoms(type, body) VALUES ('ListLink', '1 x')",
           "INSERT INTO atoms(type, body, strength, confidence) VALUES ('ConceptNode', 'z', 7, 1)",
           "INSERT INTO atom_values VALUES (1, 1, '{\"float\": \"not a list\"}')",
           "INSERT INTO atom_values VALUES (1, 1, 'not json')",
       }) {
    TempDir dir;
    {
      Kb a;
      a.load(R"((ListLink (ConceptNode "a") (ConceptNode "b")))");
      auto store = Store::open(dir.url());
      ASSERT_TRUE(store.value()->store_atomspace(a.space));
    }
    poke(dir, sql);
    auto store = Store::open(dir.url());
    ASSERT_TRUE(store) << store.error().message;
    Kb b;
    auto r = store.value()->load_atomspace(b.space);
    ASSERT_FALSE(r) << sql;
    EXPECT_NE(r.error().message.find("has bad content"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("nothing was read"), std::string::npos) << r.error().message;
    EXPECT_EQ(b.space.size(), 0U) << sql;
  }
}

TEST(Store, TwoConnectionsToOneFileWaitForEachOther) {
  TempDir dir;
  auto first = Store::open(dir.url());
  auto second = Store::open(dir.url());
  ASSERT_TRUE(first && second);
  Kb a;
  Handle x = a.atom(R"((ConceptNode "x"))");
  Handle y = a.atom(R"((ConceptNode "y"))");
  std::atomic<bool> stored{false};
  std::thread writer;
  {
    Store::Transaction t(*first.value(), true);
    ASSERT_TRUE(t.status());
    ASSERT_TRUE(first.value()->store_atom(a.space, x));
    // The second writer waits for the first one's lock instead of failing.
    writer = std::thread([&] {
      Kb b;
      Handle y2 = b.atom(R"((ConceptNode "y"))");
      EXPECT_TRUE(second.value()->store_atom(b.space, y2));
      stored = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(stored);
    ASSERT_TRUE(t.commit());
  }
  writer.join();
  EXPECT_TRUE(stored);
  (void)y;
  EXPECT_EQ(first.value()->size().value(), 2U);
}

TEST(Store, ConnectionsOpeningANewFileAtOnceAllOpenIt) {
  // Each opening switches the new file to WAL: the others wait for it,
  // within the busy timeout, instead of failing with "database is locked".
  TempDir dir;
  for (int round = 0; round < 10; ++round) {
    const std::string url = dir.url("race" + std::to_string(round) + ".db");
    std::atomic<int> opened{0};
    std::vector<std::thread> openers;
    for (int k = 0; k < 4; ++k) {
      openers.emplace_back([&] {
        auto s = Store::open(url);
        EXPECT_TRUE(s) << (s ? "" : s.error().message);
        if (s) ++opened;
      });
    }
    for (std::thread& t : openers) t.join();
    EXPECT_EQ(opened.load(), 4) << url;
  }
  // A file another connection holds exclusively: the opening waits for it.
  const std::string path = (dir.path / "held.db").string();
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "BEGIN EXCLUSIVE; CREATE TABLE t(x);", nullptr, nullptr, nullptr), SQLITE_OK);
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sqlite3_exec(raw, "ROLLBACK;", nullptr, nullptr, nullptr);
  });
  auto held = Store::open("sqlite://" + path);
  release.join();
  sqlite3_close(raw);
  EXPECT_TRUE(held) << (held ? "" : held.error().message);
}

TEST(Store, AnUncommittedTransactionLeavesTheStoreUnchanged) {
  TempDir dir;
  auto store = Store::open(dir.url());
  Kb a;
  {
    Store::Transaction t(*store.value(), true);
    ASSERT_TRUE(store.value()->store_atom(a.space, a.atom(R"((ListLink (ConceptNode "p") (ConceptNode "q")))")));
  }  // no commit
  EXPECT_EQ(store.value()->size().value(), 0U);
}

TEST(Store, BadUrlsAreRefusedWithTheFormsThatWork) {
  for (const char* url : {"mysql://x", "sqlite://", "sqlite:///tmp/x.db?sync=sometimes", "kb.db"}) {
    auto s = Store::open(url);
    ASSERT_FALSE(s) << url;
    EXPECT_FALSE(s.error().message.empty());
  }
  auto missing = Store::open("sqlite:///no/such/folder/kb.db");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

// OpenCog's storage script (examples/atomspace/persistence.scm's steps) with
// the node's type changed from RocksStorageNode.
TEST(StorageVerbs, AnOpenCogStorageScriptRuns) {
  TempDir dir;
  const std::string node = "(SQLiteStorageNode \"" + dir.url() + "\")";
  {
    Kb a;
    auto session = persist::install_storage_verbs(a.eval);
    a.load(std::string(kFacts) + "(define sto " + node + ")\n(cog-open sto)\n(store-atomspace)\n"
           "(store-atom (ConceptNode \"extra\" (stv 0.1 0.2)))\n(cog-close sto)");
  }
  Kb b;
  auto session = persist::install_storage_verbs(b.eval);
  EXPECT_EQ(b.value("(cog-storage-node)").kind, atomspace::Value::Kind::kNone);
  EXPECT_EQ(b.value("(cog-connected? " + node + ")").tv, atomspace::TruthValue::false_tv());
  b.load("(cog-open " + node + ")");
  EXPECT_EQ(b.space.size(), 1U);  // the storage node only
  EXPECT_EQ(b.value("(cog-storage-node)").atom, b.atom(node));
  EXPECT_EQ(b.value("(cog-connected? " + node + ")").tv, atomspace::TruthValue::true_tv());
  b.load(R"((fetch-incoming-set (ConceptNode "SnapRing2")))");
  EXPECT_TRUE(b.space.find_node(atomspace::types::kConceptNode, "SnapRing1"));
  b.load("(fetch-atom (ConceptNode \"SnapRing1\"))");
  atomspace::Value w = b.value(R"((cog-value (ConceptNode "SnapRing1") (PredicateNode "weight")))");
  EXPECT_EQ(w.floats, (std::vector<double>{0.25, 3}));
  b.load("(load-atomspace)");
  Kb a;
  a.load(kFacts);
  std::set<std::string> want = contents(a.space);
  want.insert(R"((ConceptNode "extra") tv 0.1 0.2)");
  std::set<std::string> got = contents(b.space);
  got.erase("(SQLiteStorageNode \"" + dir.url() + "\")");
  EXPECT_EQ(got, want);
  // Deletion reaches the store; a held atom is not deleted.
  EXPECT_EQ(b.value(R"((cog-delete! (ConceptNode "SnapRing1")))").tv, atomspace::TruthValue::false_tv());
  EXPECT_EQ(b.value(R"((cog-delete! (ConceptNode "extra")))").tv, atomspace::TruthValue::true_tv());
  b.load("(cog-close " + node + ")");
  Kb c;
  auto s2 = persist::install_storage_verbs(c.eval);
  c.load("(cog-open " + node + ") (load-atomspace)");
  EXPECT_FALSE(c.space.find_node(atomspace::types::kConceptNode, "extra"));
  EXPECT_TRUE(c.space.find_node(atomspace::types::kConceptNode, "SnapRing1"));
}

TEST(StorageVerbs, MistakesAreErrorsAtTheirPlace) {
  TempDir dir;
  Kb a;
  auto session = persist::install_storage_verbs(a.eval);
  Error e = a.load_error("(store-atom (ConceptNode \"x\"))");
  EXPECT_NE(e.message.find("no storage is open"), std::string::npos) << e.message;
  EXPECT_EQ(e.line, 1);
  e = a.load_error("(cog-open (SQLiteStorageNode \"postgresql://x/y\"))");
  EXPECT_NE(e.message.find("needs a sqlite:// URL"), std::string::npos) << e.message;
  e = a.load_error("\n  (cog-open (PostgresStorageNode \"postgresql://127.0.0.1:1/none\"))");
  EXPECT_NE(e.message.find("cannot connect"), std::string::npos) << e.message;
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.column, 3);
  e = a.load_error("(cog-open (ConceptNode \"x\"))");
  EXPECT_NE(e.message.find("usage: (cog-open STORAGE-NODE)"), std::string::npos) << e.message;
  e = a.load_error("(cog-close (SQLiteStorageNode \"" + dir.url() + "\"))");
  EXPECT_NE(e.message.find("is not open"), std::string::npos) << e.message;
}

// A small manipulation task: `names` renames its objects.
std::shared_ptr<planner::Task> tower(const std::map<std::string, std::string>& names = {}, bool swap_goal = false) {
  auto n = [&](const std::string& x) { return names.contains(x) ? names.at(x) : x; };
  using facts::Fact;
  std::vector<Fact> facts = {
      {"is-a", {"robot", "robot"}},       {"hand-free", {"robot"}},         {"is-a", {n("a"), "object"}},
      {"is-a", {n("b"), "object"}},       {"is-a", {n("c"), "object"}},     {"is-a", {"workbench", "fixed-object"}},
      {"on", {n("a"), "workbench"}},      {"on", {n("b"), n("a")}},         {"on", {n("c"), "workbench"}},
      {"clear", {n("b")}},                {"clear", {n("c")}},
  };
  std::vector<Fact> goal = {{"on", {n("a"), n(swap_goal ? "b" : "c")}}};
  auto t = facts::fact_task(std::string(ATOMPLAN_SOURCE_DIR) + "/domains/manipulation.scm", facts, goal);
  EXPECT_TRUE(t) << t.error().message;
  return t.value();
}

TEST(Lessons, TheCanonicalFormIgnoresTheObjectsNamesButNotTheirRoles) {
  auto plain = persist::canonical_form(*tower());
  auto renamed = persist::canonical_form(*tower({{"a", "Gear7"}, {"b", "Shaft2"}, {"c", "Nut"}}));
  EXPECT_EQ(plain.key, renamed.key);
  EXPECT_EQ(plain.domain, renamed.domain);
  ASSERT_EQ(plain.objects.size(), 4U);  // a, b, c and the workbench (the domain's actions name neither)
  // The same roles in the same places: a is Gear7, b is Shaft2, c is Nut.
  for (std::size_t i = 0; i < 4; ++i) {
    const std::map<std::string, std::string> to{
        {"a", "Gear7"}, {"b", "Shaft2"}, {"c", "Nut"}, {"workbench", "workbench"}};
    EXPECT_EQ(to.at(plain.objects[i]), renamed.objects[i]);
  }
  // Another goal is another task.
  EXPECT_NE(persist::canonical_form(*tower({}, true)).key, plain.key);
  EXPECT_EQ(plain.summary, "on(a, c)");
}

TEST(Lessons, APlanIsRecalledOnARenamedTaskAndReplayedFirst) {
  TempDir dir;
  auto store = Store::open(dir.url());
  ASSERT_TRUE(store);
  persist::Lessons lessons(*store.value(), "robot1");
  auto first = tower();
  std::optional<persist::Lessons::Recalled> recalled;
  planner::PlanResult r = persist::plan_with_lessons(lessons, *first, {}, &recalled);
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(recalled);
  EXPECT_NE(r.search, "memory");

  // Another robot, another connection, the same task under other names.
  auto again = Store::open(dir.url());
  persist::Lessons other(*again.value(), "robot2");
  auto renamed = tower({{"a", "Gear7"}, {"b", "Shaft2"}, {"c", "Nut"}});
  planner::PlanResult m = persist::plan_with_lessons(other, *renamed, {}, &recalled);
  ASSERT_TRUE(m.solved());
  EXPECT_EQ(m.search, "memory");
  ASSERT_TRUE(recalled);
  EXPECT_EQ(recalled->learnt_by, "robot1");
  EXPECT_EQ(m.plan.size(), r.plan.size());
  EXPECT_TRUE(planner::validate_transitions(*renamed, m.plan).valid);
  // The steps name the renamed task's objects.
  const planner::Action& a0 = renamed->actions[static_cast<std::size_t>(m.plan[0].action)];
  EXPECT_EQ(renamed->kb->name(renamed->step_args(a0, m.plan[0].values)[0]), "Shaft2");

  auto plans = other.plans();
  ASSERT_TRUE(plans);
  ASSERT_EQ(plans->size(), 1U);
  EXPECT_EQ(plans->at(0).uses, 1);
  EXPECT_EQ(plans->at(0).learnt_by, "robot1");
  EXPECT_EQ(plans->at(0).steps.size(), r.plan.size());
}

TEST(Lessons, AStalePlanIsNotUsed) {
  TempDir dir;
  auto store = Store::open(dir.url());
  persist::Lessons lessons(*store.value(), "robot1");
  auto task = tower();
  ASSERT_TRUE(persist::plan_with_lessons(lessons, *task, {}).solved());
  // The stored plan, changed behind the store's back, no longer replays.
  poke(dir, "UPDATE lesson_plans SET plan = '[{\"action\": \"stack\", \"args\": [0, 2]}]'");
  std::string stale;
  auto r = lessons.recall(*task, &stale);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r.value());
  EXPECT_NE(stale.find("does not hold"), std::string::npos) << stale;
  std::vector<std::string> notes;
  planner::PlanRequest request;
  request.on_note = [&](const std::string& n) { notes.push_back(n); };
  planner::PlanResult p = persist::plan_with_lessons(lessons, *task, request);
  ASSERT_TRUE(p.solved());
  EXPECT_NE(p.search, "memory");
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("no longer replays"), std::string::npos) << notes[0];
  // Planned anew and remembered again: the next call answers from memory.
  EXPECT_EQ(persist::plan_with_lessons(lessons, *task, {}).search, "memory");
}

TEST(Lessons, ARememberedPlanAnswersOnlyARequestWhosePromiseItKeeps) {
  using persist::Promise;
  EXPECT_EQ(persist::promise_of("bfs", false), Promise::kShortest);
  EXPECT_EQ(persist::promise_of("astar(lmcut())", false), Promise::kCheapest);
  EXPECT_EQ(persist::promise_of("astar(blind(), cost=one)", false), Promise::kShortest);
  EXPECT_EQ(persist::promise_of("gbfs(hff())", false), Promise::kNone);
  EXPECT_EQ(persist::promise_of("optimal", true), Promise::kCheapest);
  EXPECT_EQ(persist::promise_of("fast", true), Promise::kNone);
  EXPECT_TRUE(persist::keeps(Promise::kNone, Promise::kNone, true));
  EXPECT_FALSE(persist::keeps(Promise::kNone, Promise::kShortest, false));
  EXPECT_FALSE(persist::keeps(Promise::kShortest, Promise::kCheapest, true));
  EXPECT_TRUE(persist::keeps(Promise::kShortest, Promise::kCheapest, false));  // steps are the cost
  EXPECT_TRUE(persist::keeps(Promise::kCheapest, Promise::kNone, true));

  TempDir dir;
  auto store = Store::open(dir.url());
  persist::Lessons lessons(*store.value(), "robot1");
  auto task = tower();
  planner::PlanRequest fast;
  fast.alias = "fast";
  ASSERT_TRUE(persist::plan_with_lessons(lessons, *task, fast).solved());
  // A satisficing plan does not answer bfs, which promises the fewest steps;
  // bfs's plan, remembered with its promise, then answers both.
  std::vector<std::string> notes;
  planner::PlanRequest shortest;
  shortest.on_note = [&](const std::string& n) { notes.push_back(n); };
  EXPECT_NE(persist::plan_with_lessons(lessons, *task, shortest).search, "memory");
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("promises no bound, this search the fewest steps"), std::string::npos) << notes[0];
  EXPECT_EQ(persist::plan_with_lessons(lessons, *task, shortest).search, "memory");
  EXPECT_EQ(persist::plan_with_lessons(lessons, *task, fast).search, "memory");
  auto listed = lessons.plans();
  ASSERT_TRUE(listed);
  ASSERT_EQ(listed->size(), 1u);
  EXPECT_EQ(listed->front().promise, "shortest");
}

TEST(Lessons, OutcomesAreCountedPerActionAndObject) {
  TempDir dir;
  auto store = Store::open(dir.url());
  persist::Lessons lessons(*store.value(), "robot1");
  using persist::Outcome;
  for (Outcome o : {Outcome::kDone, Outcome::kGraspFailed, Outcome::kGraspFailed, Outcome::kDone}) {
    ASSERT_TRUE(lessons.record("unstack", {"Gear7", "Shaft2"}, o, "..."));
  }
  ASSERT_TRUE(lessons.record("stack", {"Gear7", "Nut"}, Outcome::kDropped, "it slipped"));
  ASSERT_TRUE(lessons.record("pickup", {"Nut", "workbench"}, Outcome::kDone, "done"));
  auto counts = lessons.outcomes();
  ASSERT_TRUE(counts);
  ASSERT_EQ(counts->size(), 3U);
  const persist::OutcomeCount& unstack = counts->at(1);  // by object, then action
  EXPECT_EQ(unstack.object, "Gear7");
  EXPECT_EQ(unstack.action, "unstack");
  EXPECT_EQ(counts->at(0).action, "stack");
  EXPECT_EQ(counts->at(0).dropped, 1);
  EXPECT_EQ(counts->at(2).object, "Nut");
  EXPECT_EQ(unstack.done, 2);
  EXPECT_EQ(unstack.grasp_failed, 2);
  auto trouble = lessons.troublesome();
  ASSERT_TRUE(trouble);
  ASSERT_EQ(trouble->size(), 1U);
  EXPECT_EQ(trouble->at(0), "Gear7: 2 failed grasps and 1 drop in 5 steps");
}

TEST(Belief, TheOperatorsFactsAndGoalRoundTripInOrder) {
  TempDir dir;
  auto store = Store::open(dir.url());
  facts::Belief b;
  b.facts = {{{"on", {"SnapRing1", "SnapRing2"}}, "SnapRing1 is on SnapRing2."},
             {{"is-a", {"SnapRing1", "object"}}, "SnapRing1 is an object."},
             {{"clear", {"SnapRing1"}}, "SnapRing1 is clear."}};
  b.goal = {{{"on", {"SnapRing2", "workbench"}}, "Put SnapRing2 on the workbench."}};
  ASSERT_TRUE(persist::write_belief(*store.value(), {}, b));
  auto back = persist::read_belief(*store.value());
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back.value(), b);
  facts::Belief less = b;
  less.facts.erase(less.facts.begin());
  ASSERT_TRUE(persist::write_belief(*store.value(), b, less));
  EXPECT_EQ(persist::read_belief(*store.value()).value(), less);
}

// A real PostgreSQL server for the tests of this binary, started once.
class Postgres : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    std::string cmd = std::string(ATOMPLAN_SOURCE_DIR) + "/tests/postgres.sh start " + (dir_->path / "pg").string();
    std::FILE* p = popen(cmd.c_str(), "r");
    char buf[512] = {0};
    if (p != nullptr && std::fgets(buf, sizeof buf, p) != nullptr) url_ = buf;
    int rc = p != nullptr ? pclose(p) : -1;
    while (!url_.empty() && url_.back() == '\n') url_.pop_back();
    if (rc != 0) url_.clear();
  }
  static void TearDownTestSuite() {
    std::string cmd = std::string(ATOMPLAN_SOURCE_DIR) + "/tests/postgres.sh stop " + (dir_->path / "pg").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    delete dir_;
  }
  void SetUp() override { ASSERT_FALSE(url_.empty()) << "tests/postgres.sh could not start a server"; }
  // A clean database for each test.
  std::string fresh() {
    auto s = Store::open(url_);
    EXPECT_TRUE(s) << s.error().message;
    EXPECT_TRUE(s.value()->database().exec("DROP SCHEMA public CASCADE; CREATE SCHEMA public"));
    return url_;
  }
  static TempDir* dir_;
  static std::string url_;
};
TempDir* Postgres::dir_ = nullptr;
std::string Postgres::url_;

TEST_F(Postgres, RoundTrip) { round_trip(fresh()); }

TEST_F(Postgres, ConnectionsSeeEachOthersAtomsAndWaitForTheWriteLock) {
  std::string url = fresh();
  auto first = Store::open(url);
  auto second = Store::open(url);
  ASSERT_TRUE(first && second);
  Kb a;
  Handle x = a.atom(R"((EvaluationLink (PredicateNode "on") (ListLink (ConceptNode "x") (ConceptNode "y"))))");
  std::atomic<bool> stored{false};
  std::thread writer;
  {
    Store::Transaction t(*first.value(), true);
    ASSERT_TRUE(first.value()->store_atom(a.space, x));
    writer = std::thread([&] {
      Kb b;
      EXPECT_TRUE(second.value()->store_atom(b.space, b.atom(R"((ConceptNode "z"))")));
      stored = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(stored);
    ASSERT_TRUE(t.commit());
  }
  writer.join();
  Kb c;
  ASSERT_TRUE(second.value()->load_atomspace(c.space));
  EXPECT_TRUE(c.space.find_node(atomspace::types::kConceptNode, "z"));
  EXPECT_EQ(c.space.of_type(atomspace::types::kEvaluationLink).size(), 1U);
}

TEST_F(Postgres, LessonsAreSharedThroughTheDatabase) {
  std::string url = fresh();
  auto one = Store::open(url);
  auto two = Store::open(url);
  persist::Lessons first(*one.value(), "robot1"), second(*two.value(), "robot2");
  ASSERT_TRUE(persist::plan_with_lessons(first, *tower(), {}).solved());
  std::optional<persist::Lessons::Recalled> recalled;
  EXPECT_EQ(persist::plan_with_lessons(second, *tower({{"a", "x"}, {"b", "y"}, {"c", "z"}}), {}, &recalled).search,
            "memory");
  ASSERT_TRUE(recalled);
  EXPECT_EQ(recalled->learnt_by, "robot1");
}

TEST_F(Postgres, AnOpenCogStorageScriptRunsWithThePostgresNode) {
  std::string url = fresh();
  {
    Kb a;
    auto session = persist::install_storage_verbs(a.eval);
    a.load(std::string(kFacts) + "(cog-open (PostgresStorageNode \"" + url + "\")) (store-atomspace)");
  }
  Kb b;
  auto session = persist::install_storage_verbs(b.eval);
  b.load("(cog-open (PostgresStorageNode \"" + url + "\")) (load-atomspace)");
  Kb a;
  a.load(kFacts);
  std::set<std::string> got = contents(b.space);
  got.erase("(PostgresStorageNode \"" + url + "\")");
  EXPECT_EQ(got, contents(a.space));
}

}  // namespace
}  // namespace atomplan
