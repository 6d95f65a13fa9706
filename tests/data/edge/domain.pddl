; A one-action domain for the tasks whose answer is known without search.
(define (domain edge) (:requirements :strips :equality :negative-preconditions)
  (:predicates (p ?x) (q ?x))
  (:action make-q :parameters (?x) :precondition (p ?x) :effect (q ?x)))
