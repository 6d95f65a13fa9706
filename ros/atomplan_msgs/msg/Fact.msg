# A fact in the operator's vocabulary: on, is-a, in-hand, clear, hand-free.
string predicate
string[] args
