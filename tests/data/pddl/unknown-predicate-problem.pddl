(define (problem oops) (:domain rooms) (:objects r2d2 - robot)
  (:init (at r2d2 home) (flying r2d2))
  (:goal (at r2d2 home)))
