(define (domain derived)
  (:requirements :strips :derived-predicates)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
