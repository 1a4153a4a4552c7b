;; `hybrid` is declared `(either cat parrot)`: it counts as a cat and as a parrot, so it fills
;; parameters of type cat, mammal, parrot, bird and animal.
(define (problem zoo-1)
  (:domain zoo)
  (:objects tweety - parrot
            felix - cat
            fido - dog
            c1 c2 - cage
            seed - food
            hybrid - (either cat parrot))
  (:init (in rex c1) (in tweety c1) (tame rex)
         (likes rex kibble) (likes tweety seed) (likes felix kibble) (likes hybrid seed)
         (likes fido kibble) (fed fido))
  (:goal (forall (?a - animal) (fed ?a))))
