; facts-and-queries.scm -- the knowledge base on its own: facts about the
; paper's workbench, and queries over them. Run with
;   atomplan run examples/facts-and-queries.scm

; Objects and fixed surfaces.
(Inheritance (Concept "SnapRing1") (Concept "object"))
(Inheritance (Concept "SnapRing2") (Concept "object"))
(Inheritance (Concept "BearingSleeve1") (Concept "object"))
(Inheritance (Concept "RedBin") (Concept "fixed-object"))
(Inheritance (Concept "workbench") (Concept "fixed-object"))

; What is where (the operator said "SnapRing1 is on SnapRing2").
(Evaluation (Predicate "on") (List (Concept "SnapRing2") (Concept "RedBin")))
(Evaluation (Predicate "on") (List (Concept "SnapRing1") (Concept "SnapRing2")))
(Evaluation (Predicate "clear") (Concept "SnapRing1"))
(Evaluation (Predicate "in-hand") (Concept "BearingSleeve1"))

; Which objects rest on another object?
(define stacked
  (Get
    (VariableList
      (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (TypedVariable (Variable "$y") (Type "ConceptNode")))
    (And
      (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))
      (Inheritance (Variable "$y") (Concept "object")))))
(cog-execute! stacked)

; Which clear objects could the robot unstack? Write the answer as facts.
(cog-execute!
  (Bind
    (VariableList
      (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (TypedVariable (Variable "$y") (Type "ConceptNode")))
    (And
      (Evaluation (Predicate "clear") (Variable "$x"))
      (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))
      (Inheritance (Variable "$y") (Concept "object"))
      (Absent (Evaluation (Predicate "in-hand") (Variable "$z"))))
    (Evaluation (Predicate "can-unstack") (List (Variable "$x") (Variable "$y")))))

; The hand is not free, so nothing can be unstacked; drop what it holds:
(cog-execute!
  (Bind
    (TypedVariable (Variable "$h") (Type "ConceptNode"))
    (Evaluation (Predicate "in-hand") (Variable "$h"))
    (Delete (Evaluation (Predicate "in-hand") (Variable "$h")))))

; ... and ask again.
(cog-execute!
  (Get
    (VariableList
      (TypedVariable (Variable "$x") (Type "ConceptNode"))
      (TypedVariable (Variable "$y") (Type "ConceptNode")))
    (And
      (Evaluation (Predicate "clear") (Variable "$x"))
      (Evaluation (Predicate "on") (List (Variable "$x") (Variable "$y")))
      (Inheritance (Variable "$y") (Concept "object"))
      (Absent (Evaluation (Predicate "in-hand") (Variable "$z"))))))
