; (q o1) needs (p o1), which nothing makes true: exit 3.
(define (problem goal-unreachable) (:domain edge) (:objects o1 o2) (:init (p o2)) (:goal (q o1)))
