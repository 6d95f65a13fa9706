#include "planner/task/state_view.h"

namespace atomplan::planner {

StateView::StateView(const Task& task) : AtomView(task.kb->shared_table_ptr()), task_(task) {
  bits_[0] = &shared_;
  bits_[1] = &state_;
  for (Handle f : task.static_facts) add_closure(f);
  for (Handle f : task.initial) add_structure(f);
}

void StateView::add_closure(Handle h) {
  if (test(shared_, h)) return;
  set(shared_, h);
  for (Handle o : table_->outgoing(h)) add_closure(o);
}

void StateView::add_structure(Handle fluent) {
  for (Handle o : table_->outgoing(fluent)) {
    if (test(shared_, o)) continue;
    if (!task_.is_fluent(o)) add_closure(o);
  }
}

void StateView::load(const State& s) {
  for (Handle h : loaded_) state_[h.id / 64] = 0;
  loaded_ = s;
  for (Handle h : s) set(state_, h);
}

}  // namespace atomplan::planner
