; The goal names an object the problem does not declare: bad input, exit 2.
(define (problem goal-unknown-object) (:domain edge) (:objects o1 o2) (:init (p o1)) (:goal (q o9)))
