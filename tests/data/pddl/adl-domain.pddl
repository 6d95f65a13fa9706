(define (domain fancy)
  (:requirements :strips :conditional-effects)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p))))
