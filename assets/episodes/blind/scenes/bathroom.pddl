; A small accessible bathroom: the arm on the wheelchair fetches towels and toiletries from the
; counter, the bath shelf and the two cabinets, hangs towels on the rail, works the taps, fills
; the tooth mug, unscrews bottle caps and wipes the counter with a face cloth.
(define (domain bathroom)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item fixture furniture - object
    towel cloth bottle cup brush grooming paper - item
    tap toilet - fixture
    cabinet rail surface - furniture)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (in ?i - item ?c - cabinet)
    (open ?c - cabinet)
    (running ?t - tap)
    (capped ?b - bottle)
    (filled ?c - cup))

  ; Pick an item up from the counter, a shelf, the rail or the top of a cabinet.
  (:action pick_up
    :parameters (?i - item ?f - furniture)
    :precondition (and (hand_empty) (on ?i ?f))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?f))))

  ; Take an item out of an open cabinet.
  (:action take_out
    :parameters (?i - item ?c - cabinet)
    :precondition (and (hand_empty) (open ?c) (in ?i ?c))
    :effect (and (holding ?i) (not (hand_empty)) (not (in ?i ?c))))

  ; Put the held item back into an open cabinet.
  (:action put_back
    :parameters (?i - item ?c - cabinet)
    :precondition (and (holding ?i) (open ?c))
    :effect (and (in ?i ?c) (hand_empty) (not (holding ?i))))

  ; Set the held item down on the counter or a shelf.
  (:action put_down
    :parameters (?i - item ?s - surface)
    :precondition (holding ?i)
    :effect (and (on ?i ?s) (hand_empty) (not (holding ?i))))

  ; Hang the held towel on the towel rail.
  (:action hang_up
    :parameters (?t - towel ?r - rail)
    :precondition (holding ?t)
    :effect (and (on ?t ?r) (hand_empty) (not (holding ?t))))

  ; Give the held item to the person.
  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action open
    :parameters (?c - cabinet)
    :precondition (and (hand_empty) (not (open ?c)))
    :effect (open ?c))

  (:action close
    :parameters (?c - cabinet)
    :precondition (and (hand_empty) (open ?c))
    :effect (not (open ?c)))

  (:action turn_on
    :parameters (?t - tap)
    :precondition (and (hand_empty) (not (running ?t)))
    :effect (running ?t))

  (:action turn_off
    :parameters (?t - tap)
    :precondition (and (hand_empty) (running ?t))
    :effect (not (running ?t)))

  ; Hold the cup under a running tap.
  (:action fill
    :parameters (?c - cup ?t - tap)
    :precondition (and (holding ?c) (running ?t) (not (filled ?c)))
    :effect (filled ?c))

  ; Twist the cap off a held bottle.
  (:action unscrew
    :parameters (?b - bottle)
    :precondition (and (holding ?b) (capped ?b))
    :effect (not (capped ?b)))

  ; Wipe the counter or a shelf with the held cloth.
  (:action wipe
    :parameters (?c - cloth ?s - surface)
    :precondition (holding ?c)
    :effect (and)))
