; The goal holds already: the empty plan, exit 0.
(define (problem goal-true) (:domain edge) (:objects o1 o2) (:init (p o1) (q o1)) (:goal (q o1)))
