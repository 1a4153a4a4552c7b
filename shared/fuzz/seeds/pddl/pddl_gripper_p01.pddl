;; Two rooms, three balls, two grippers; the right gripper already carries ball3.
(define (problem gripper-2-3)
   (:domain gripper-strips)
   (:objects rooma roomb - room
             ball1 ball2 ball3 - ball
             left right - gripper)
   (:init (at-robby rooma)
          (free left)
          (carry ball3 right)
          (at ball1 rooma)
          (at ball2 rooma))
   (:goal (and (at ball1 roomb)
               (at ball2 roomb)
               (at ball3 roomb))))
