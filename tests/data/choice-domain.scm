; The lights domain with a ChoiceLink precondition (walk through a door or
; a corridor): the grounded engine refuses it, the lifted engine plans it.
(define (room v) (TypedVariable (Variable v) (Type "ConceptNode")))
(DefineLink (DefinedSchema "walk")
  (QueryLink
    (VariableList (room "$from") (room "$to"))
    (And (Present (Evaluation (Predicate "at") (Variable "$from")))
         (Choice (Evaluation (Predicate "door") (List (Variable "$from") (Variable "$to")))
                 (Evaluation (Predicate "corridor") (List (Variable "$from") (Variable "$to")))))
    (Evaluation (Predicate "at") (Variable "$to"))
    (Delete (Evaluation (Predicate "at") (Variable "$from")))))
(DefineLink (DefinedSchema "switch-on")
  (QueryLink
    (VariableList (room "$r"))
    (And (Present (Evaluation (Predicate "at") (Variable "$r")))
         (Absent (Evaluation (Predicate "lit") (Variable "$r"))))
    (Evaluation (Predicate "lit") (Variable "$r"))))
