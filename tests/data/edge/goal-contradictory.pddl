; (q o1) and not (q o1): exit 3.
(define (problem goal-contradictory) (:domain edge) (:objects o1 o2) (:init (p o1)) (:goal (and (q o1) (not (q o1)))))
