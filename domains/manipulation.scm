; manipulation.scm -- the paper's four manipulation actions, as QueryLinks.
;
; Each action is a QueryLink named by a DefineLink of a DefinedSchemaNode:
;   (QueryLink <variables> <preconditions> <effect> <effect> ...)
; An effect is an atom to add, or (DeleteLink <atom>) to remove. Variables are
; typed (ConceptNode) so that they never match the actions' own clauses.
;
; Vocabulary:
;   (Inheritance X (Concept "object"))        X is a movable object
;   (Inheritance S (Concept "fixed-object"))  S is a fixed surface (workbench, bins)
;   (Inheritance R (Concept "robot"))         R is the robot
;   (Evaluation (Predicate "on") (List X Y))  X rests directly on Y
;   (Evaluation (Predicate "clear") X)        nothing rests on object X
;   (Evaluation (Predicate "in-hand") X)      the robot holds X
;   (Evaluation (Predicate "hand-free") R)    robot R holds nothing
; Fixed surfaces hold any number of objects, so they have no clear fact.

(use-modules (opencog) (opencog exec))

(define (object v)  (TypedVariable (Variable v) (Type "ConceptNode")))
(define (on x y)    (Evaluation (Predicate "on") (List x y)))
(define (clear x)   (Evaluation (Predicate "clear") x))
(define (in-hand x) (Evaluation (Predicate "in-hand") x))
(define (hand-free r) (Evaluation (Predicate "hand-free") r))
(define (is-a x kind) (Inheritance x (Concept kind)))

(define X (Variable "$x"))
(define Y (Variable "$y"))
(define S (Variable "$s"))
(define R (Variable "$robot"))

; pickup(X, S): X is clear and rests on fixed surface S, the hand is free
;               -> X is in the hand.
(DefineLink
  (DefinedSchema "pickup")
  (QueryLink
    (VariableList (object "$x") (object "$s") (object "$robot"))
    (And
      (Present (is-a X "object") (is-a S "fixed-object") (is-a R "robot")
               (clear X) (on X S) (hand-free R)))
    (in-hand X)
    (Delete (on X S))
    (Delete (clear X))
    (Delete (hand-free R))))

; place(X, S): X is in the hand, S is a fixed surface
;              -> X rests on S, X is clear, the hand is free.
(DefineLink
  (DefinedSchema "place")
  (QueryLink
    (VariableList (object "$x") (object "$s") (object "$robot"))
    (And
      (Present (is-a S "fixed-object") (is-a R "robot") (in-hand X)))
    (on X S)
    (clear X)
    (hand-free R)
    (Delete (in-hand X))))

; unstack(X, Y): X is clear and rests on object Y, the hand is free
;                -> X is in the hand, Y is clear.
(DefineLink
  (DefinedSchema "unstack")
  (QueryLink
    (VariableList (object "$x") (object "$y") (object "$robot"))
    (And
      (Present (is-a X "object") (is-a Y "object") (is-a R "robot")
               (clear X) (on X Y) (hand-free R)))
    (in-hand X)
    (clear Y)
    (Delete (on X Y))
    (Delete (clear X))
    (Delete (hand-free R))))

; stack(X, Y): X is in the hand, Y is a clear object
;              -> X rests on Y, Y is no longer clear, X is clear, the hand is free.
(DefineLink
  (DefinedSchema "stack")
  (QueryLink
    (VariableList (object "$x") (object "$y") (object "$robot"))
    (And
      (Present (is-a Y "object") (is-a R "robot") (in-hand X) (clear Y)))
    (on X Y)
    (clear X)
    (hand-free R)
    (Delete (in-hand X))
    (Delete (clear Y))))

; The arguments of a plan step: the robot variable only ties the hand.
(Evaluation (Predicate "parameters") (List (DefinedSchema "pickup") (List X S)))
(Evaluation (Predicate "parameters") (List (DefinedSchema "place") (List X S)))
(Evaluation (Predicate "parameters") (List (DefinedSchema "unstack") (List X Y)))
(Evaluation (Predicate "parameters") (List (DefinedSchema "stack") (List X Y)))

; Facts that cannot hold together (checked before planning):
; an object rests on one thing, not on itself, not in a cycle; one object in the hand.
(Evaluation (Predicate "functional") (Predicate "on"))
(Evaluation (Predicate "irreflexive") (Predicate "on"))
(Evaluation (Predicate "acyclic") (Predicate "on"))
(Evaluation (Predicate "at-most-one") (Predicate "in-hand"))

; The paper's search alternates: after a pick (pickup, unstack) comes a put
; (place, stack), and the other way round.
(Evaluation (Predicate "follows") (List (DefinedSchema "pickup") (DefinedSchema "place")))
(Evaluation (Predicate "follows") (List (DefinedSchema "pickup") (DefinedSchema "stack")))
(Evaluation (Predicate "follows") (List (DefinedSchema "unstack") (DefinedSchema "place")))
(Evaluation (Predicate "follows") (List (DefinedSchema "unstack") (DefinedSchema "stack")))
(Evaluation (Predicate "follows") (List (DefinedSchema "place") (DefinedSchema "pickup")))
(Evaluation (Predicate "follows") (List (DefinedSchema "place") (DefinedSchema "unstack")))
(Evaluation (Predicate "follows") (List (DefinedSchema "stack") (DefinedSchema "pickup")))
(Evaluation (Predicate "follows") (List (DefinedSchema "stack") (DefinedSchema "unstack")))
