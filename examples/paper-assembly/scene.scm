; What the robot knows of its workcell before it looks (the paper's Figure 3):
; which AprilTag (tag36h11) is on which cube, where the surfaces lie in the
; image of the camera above the workcell, the camera, and the sizes.
(define (tag id name) (Evaluation (Predicate "tag") (List (Number id) (Concept name))))
(define (region name x0 y0 x1 y1)
  (Evaluation (Predicate "region") (List (Concept name) (Number x0) (Number y0) (Number x1) (Number y1))))
(define (object name) (Inheritance (Concept name) (Concept "object")))
(define (fixed name) (Inheritance (Concept name) (Concept "fixed-object")))

(tag 0 "SnapRing1")
(tag 1 "SnapRing2")
(tag 2 "BearingSleeve1")
(tag 3 "BearingSleeve2")
(tag 4 "RecirculatingBallSleeve")
(object "SnapRing1")
(object "SnapRing2")
(object "BearingSleeve1")
(object "BearingSleeve2")
(object "RecirculatingBallSleeve")

(region "PurpleBin" 20 20 260 220)
(region "GreenBin" 270 20 510 220)
(region "RedBin" 520 20 760 220)
(region "BlueBin" 770 20 1010 220)
(region "YellowBin" 1020 20 1260 220)
(region "workbench" 20 250 1260 460)
(fixed "PurpleBin")
(fixed "GreenBin")
(fixed "RedBin")
(fixed "BlueBin")
(fixed "YellowBin")
(fixed "workbench")

; fx fy cx cy (pixels) and the camera's height above the surfaces (metres).
(Evaluation (Predicate "camera") (List (Number 900) (Number 900) (Number 640) (Number 240) (Number 1.0)))
(Evaluation (Predicate "image-size") (List (Number 1280) (Number 480)))
(Evaluation (Predicate "tag-size") (Number 0.05))
(Evaluation (Predicate "cube-size") (Number 0.06))
