; The goal tower c-a-b stands on b, and b sits on c, which the tower needs:
; c must be freed before a goes onto b (for the IPC-2000 blocks domain).
(define (problem tower-on-a-needed-block)
  (:domain BLOCKS)
  (:objects a b c)
  (:init (handempty) (ontable a) (clear a) (on b c) (clear b) (ontable c))
  (:goal (and (on a b) (on c a))))
