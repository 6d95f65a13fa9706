(define (problem tiny) (:domain any) (:objects) (:init (p)) (:goal (q)))
