(define (domain numeric)
  (:requirements :strips)
  (:predicates (p) (q))
  (:action a
    :parameters ()
    :precondition (> (p) (q))
    :effect (not (p))))
