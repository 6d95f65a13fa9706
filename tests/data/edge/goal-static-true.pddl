; (not (= o1 o2)) is true in every state: one step, exit 0.
(define (problem goal-static-true) (:domain edge) (:objects o1 o2) (:init (p o1)) (:goal (and (q o1) (not (= o1 o2)))))
