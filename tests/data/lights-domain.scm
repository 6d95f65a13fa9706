; A domain the C++ has never heard of: a robot walks between rooms and
; switches lights on. Written in Atomese only.
(define (room v) (TypedVariable (Variable v) (Type "ConceptNode")))
(DefineLink (DefinedSchema "walk")
  (QueryLink
    (VariableList (room "$from") (room "$to"))
    (And (Present (Evaluation (Predicate "at") (Variable "$from"))
                  (Evaluation (Predicate "door") (List (Variable "$from") (Variable "$to")))))
    (Evaluation (Predicate "at") (Variable "$to"))
    (Delete (Evaluation (Predicate "at") (Variable "$from")))))
(DefineLink (DefinedSchema "switch-on")
  (QueryLink
    (VariableList (room "$r"))
    (And (Present (Evaluation (Predicate "at") (Variable "$r")))
         (Absent (Evaluation (Predicate "lit") (Variable "$r"))))
    (Evaluation (Predicate "lit") (Variable "$r"))))
