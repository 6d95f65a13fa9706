; Negative preconditions, equality, constants and an either type.
(define (domain rooms)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room corridor - place robot)
  (:constants home - room)
  (:predicates (at ?r - robot ?p - place) (door ?a - place ?b - place) (lit ?p - (either room corridor)))
  (:action walk
    :parameters (?r - robot ?from - place ?to - place)
    :precondition (and (at ?r ?from) (door ?from ?to) (not (= ?from ?to)))
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action switch-on
    :parameters (?r - robot ?p - (either room corridor))
    :precondition (and (at ?r ?p) (not (lit ?p)))
    :effect (lit ?p)))
