; (= o1 o2) is false in every state: exit 3.
(define (problem goal-static-false) (:domain edge) (:objects o1 o2) (:init (p o1)) (:goal (and (q o1) (= o1 o2))))
