; The 5-object assembly of the paper (Thiella et al., AIRO 2021, Table 1).
; Each part starts in its bin; the operator told the robot what its camera
; could not see: "SnapRing1 is on SnapRing2", "BearingSleeve1 is on
; BearingSleeve2". Goal: the tower, bottom to top, SnapRing1, BearingSleeve1,
; RecirculatingBallSleeve, BearingSleeve2, SnapRing2 on the workbench.
;   atomplan plan domains/manipulation.scm examples/paper-assembly/problem.scm

(define (object name) (Inheritance (Concept name) (Concept "object")))
(define (fixed name) (Inheritance (Concept name) (Concept "fixed-object")))
(define (on x y) (Evaluation (Predicate "on") (List (Concept x) (Concept y))))
(define (clear x) (Evaluation (Predicate "clear") (Concept x)))

(Inheritance (Concept "robot") (Concept "robot"))
(Evaluation (Predicate "hand-free") (Concept "robot"))

(object "SnapRing1")
(object "SnapRing2")
(object "BearingSleeve1")
(object "BearingSleeve2")
(object "RecirculatingBallSleeve")
(fixed "workbench")
(fixed "PurpleBin")
(fixed "GreenBin")
(fixed "RedBin")
(fixed "BlueBin")
(fixed "YellowBin")

(on "SnapRing2" "RedBin")
(on "SnapRing1" "SnapRing2")
(clear "SnapRing1")
(on "BearingSleeve2" "BlueBin")
(on "BearingSleeve1" "BearingSleeve2")
(clear "BearingSleeve1")
(on "RecirculatingBallSleeve" "GreenBin")
(clear "RecirculatingBallSleeve")

(DefineLink
  (DefinedPredicate "goal")
  (And
    (on "SnapRing1" "workbench")
    (on "BearingSleeve1" "SnapRing1")
    (on "RecirculatingBallSleeve" "BearingSleeve1")
    (on "BearingSleeve2" "RecirculatingBallSleeve")
    (on "SnapRing2" "BearingSleeve2")))
