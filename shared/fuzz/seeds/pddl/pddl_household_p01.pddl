;; A small kitchen: the robot stands at the counter holding a knife; the cabinet is open.
(define (problem household-kitchen-1)
  (:domain household)
  (:objects robot - agent
            counterLoc fridgeLoc - location
            countertop cabinet - receptacle
            apple knife mug - item)
  (:init (atLocation robot counterLoc)
         (objectAtLocation countertop counterLoc)
         (objectAtLocation cabinet counterLoc)
         (objectAtLocation Microwave counterLoc)
         (objectAtLocation Sink counterLoc)
         (objectAtLocation Fridge fridgeLoc)
         (objectAtLocation apple counterLoc) (inReceptacle apple countertop)
         (objectAtLocation mug counterLoc) (inReceptacle mug cabinet)
         (holds robot knife)
         (openable cabinet) (openable Microwave) (openable Fridge)
         (opened cabinet)
         (sliceable apple) (isKnife knife)
         (toggleable Microwave) (toggleable Sink)
         (cleanable mug) (cleanable knife)
         (heatable mug) (heatable apple) (coolable apple))
  (:goal (and (sliced apple) (isHot mug) (inReceptacle mug countertop))))
