; One action in the manipulation vocabulary that is none of the paper's four:
; move(X, Y, Z) takes clear X from Y onto clear object Z in one step. The
; shell explains its steps from the plan's causal links.
(use-modules (opencog) (opencog exec))

(define (object v) (TypedVariable (Variable v) (Type "ConceptNode")))
(define (on x y)   (Evaluation (Predicate "on") (List x y)))
(define (clear x)  (Evaluation (Predicate "clear") x))
(define (is-a x kind) (Inheritance x (Concept kind)))

(define X (Variable "$x"))
(define Y (Variable "$y"))
(define Z (Variable "$z"))

(DefineLink
  (DefinedSchema "move")
  (QueryLink
    (VariableList (object "$x") (object "$y") (object "$z"))
    (And
      (Present (is-a X "object") (is-a Z "object") (clear X) (on X Y) (clear Z))
      (Not (Equal X Z)))
    (on X Z)
    (clear Y)
    (Delete (on X Y))
    (Delete (clear Z))))
