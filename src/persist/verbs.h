// OpenCog's storage verbs (its `persist` module of 2023) for the Atomese
// reader: cog-open, cog-close, cog-connected?, cog-storage-node, store-atom,
// store-value, fetch-atom, fetch-value, fetch-incoming-set,
// fetch-incoming-by-type, load-atomspace, load-atoms-of-type,
// store-atomspace, barrier, and cog-delete! / cog-delete-recursive! that also
// delete from the open storage. Each takes an optional StorageNode last, as
// OpenCog's; without one, the first node opened is used.
//
// A storage node is (SQLiteStorageNode "sqlite:///path.db") or
// (PostgresStorageNode "postgresql://..."): an OpenCog script written for
// RocksStorageNode runs with the node's type changed (a SQLiteStorageNode
// takes a rocks:///path URL as the SQLite file at that path).
#pragma once

#include <memory>

#include "atomese/reader.h"

namespace atomplan::persist {

class Store;

// The storage nodes an evaluator opened; it closes them when destroyed.
class StorageSession;

// Adds the verbs to `evaluator`; the session lives as long as the evaluator
// uses it (the verbs share it).
std::shared_ptr<StorageSession> install_storage_verbs(atomese::Evaluator& evaluator);

}  // namespace atomplan::persist
