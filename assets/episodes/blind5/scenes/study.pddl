; A study: the arm fetches books, pens and glasses, works the glazed bookcase, the e-reader and the tablet, the lamps, the curtains, the record player and the globe.
(define (domain reading_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable bookcase lamp curtain turntable globe - object
    book device pen specs paper - portable
  )
  (:predicates
    (free_gripper)
    (gripping ?p - portable)
    (shelved ?p - portable ?c - bookcase)
    (behind_glass ?p - portable)
    (glass_open ?c - bookcase)
    (locked ?c - bookcase)
    (book_open ?b - book)
    (on_charge ?d - device)
    (screen_awake ?d - device)
    (charged ?d - device)
    (capped ?p - pen)
    (shining ?l - lamp)
    (bulb_in ?l - lamp)
    (drawn ?c - curtain)
    (spinning ?r - turntable)
    (record_on ?r - turntable)
    (turning ?g - globe)
  )
  (:action pick
    :parameters (?p - portable)
    :precondition (and (free_gripper) (not (behind_glass ?p)))
    :effect (and (gripping ?p) (not (free_gripper))))
  (:action hand_me
    :parameters (?p - portable)
    :precondition (gripping ?p)
    :effect (and (not (gripping ?p)) (free_gripper)))
  (:action take_down
    :parameters (?p - portable ?c - bookcase)
    :precondition (and (free_gripper) (shelved ?p ?c) (glass_open ?c))
    :effect (and (gripping ?p) (not (free_gripper)) (not (shelved ?p ?c)) (not (behind_glass ?p))))
  (:action reshelve
    :parameters (?p - portable ?c - bookcase)
    :precondition (and (gripping ?p) (glass_open ?c))
    :effect (and (shelved ?p ?c) (behind_glass ?p) (free_gripper) (not (gripping ?p))))
  (:action unlock_case
    :parameters (?c - bookcase)
    :precondition (locked ?c)
    :effect (not (locked ?c)))
  (:action lock_case
    :parameters (?c - bookcase)
    :precondition (not (locked ?c))
    :effect (locked ?c))
  (:action open_case
    :parameters (?c - bookcase)
    :precondition (and (not (glass_open ?c)) (not (locked ?c)))
    :effect (glass_open ?c))
  (:action close_case
    :parameters (?c - bookcase)
    :precondition (glass_open ?c)
    :effect (not (glass_open ?c)))
  (:action open_book
    :parameters (?b - book)
    :precondition (and (not (book_open ?b)) (not (behind_glass ?b)))
    :effect (book_open ?b))
  (:action close_book
    :parameters (?b - book)
    :precondition (book_open ?b)
    :effect (not (book_open ?b)))
  (:action plug_in
    :parameters (?d - device)
    :precondition (not (on_charge ?d))
    :effect (on_charge ?d))
  (:action unplug
    :parameters (?d - device)
    :precondition (on_charge ?d)
    :effect (not (on_charge ?d)))
  (:action wake
    :parameters (?d - device)
    :precondition (and (not (screen_awake ?d)) (charged ?d))
    :effect (screen_awake ?d))
  (:action sleep_screen
    :parameters (?d - device)
    :precondition (screen_awake ?d)
    :effect (not (screen_awake ?d)))
  (:action recharge
    :parameters (?d - device)
    :precondition (and (on_charge ?d) (not (charged ?d)))
    :effect (charged ?d))
  (:action uncap_pen
    :parameters (?p - pen)
    :precondition (capped ?p)
    :effect (not (capped ?p)))
  (:action cap_pen
    :parameters (?p - pen)
    :precondition (not (capped ?p))
    :effect (capped ?p))
  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (and (not (shining ?l)) (bulb_in ?l))
    :effect (shining ?l))
  (:action lamp_off
    :parameters (?l - lamp)
    :precondition (shining ?l)
    :effect (not (shining ?l)))
  (:action change_bulb
    :parameters (?l - lamp)
    :precondition (not (bulb_in ?l))
    :effect (bulb_in ?l))
  (:action close_curtains
    :parameters (?c - curtain)
    :precondition (not (drawn ?c))
    :effect (drawn ?c))
  (:action open_curtains
    :parameters (?c - curtain)
    :precondition (drawn ?c)
    :effect (not (drawn ?c)))
  (:action play_record
    :parameters (?r - turntable)
    :precondition (and (not (spinning ?r)) (record_on ?r))
    :effect (spinning ?r))
  (:action stop_record
    :parameters (?r - turntable)
    :precondition (spinning ?r)
    :effect (not (spinning ?r)))
  (:action put_record_on
    :parameters (?r - turntable)
    :precondition (not (record_on ?r))
    :effect (record_on ?r))
  (:action spin_globe
    :parameters (?g - globe)
    :precondition (not (turning ?g))
    :effect (turning ?g))
  (:action stop_globe
    :parameters (?g - globe)
    :precondition (turning ?g)
    :effect (not (turning ?g))))
