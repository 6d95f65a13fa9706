; lights-problem.scm's rooms, with a goal that forbids a fact: the pantry and
; the hall lit, the kitchen, on the way between them, left dark.
(Evaluation (Predicate "at") (Concept "hall"))
(Evaluation (Predicate "door") (List (Concept "hall") (Concept "kitchen")))
(Evaluation (Predicate "door") (List (Concept "kitchen") (Concept "hall")))
(Evaluation (Predicate "door") (List (Concept "kitchen") (Concept "pantry")))
(Evaluation (Predicate "door") (List (Concept "pantry") (Concept "kitchen")))
(DefineLink (DefinedPredicate "goal")
  (And (Evaluation (Predicate "lit") (Concept "pantry"))
       (Evaluation (Predicate "lit") (Concept "hall"))
       (Absent (Evaluation (Predicate "lit") (Concept "kitchen")))))
