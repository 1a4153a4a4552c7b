;; Three blocks: C on A, A and B on the table; build the tower A on B on C.
(define (problem BLOCKS-3-0)
(:domain BLOCKS)
(:objects A B C - block)
(:INIT (CLEAR C) (CLEAR B) (ON C A) (ONTABLE A) (ONTABLE B) (HANDEMPTY))
(:goal (AND (ON A B) (ON B C)))
)
