; A tack room at a stable yard: the arm passes bridles, rugs, grooming kit and treats, works the hasp of the tack trunk, buckles and soaps bridles, hangs rugs on the rail, and works the kettle, the radio, the yard supply and the dehumidifier.
(define (domain tack_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    gear tacktrunk kettle radio dehumidifier - object
    bridle rug grooming treat - gear
  )
  (:predicates
    (grabber_free)
    (supply_live)
    (gripped ?g - gear)
    (in_trunk ?g - gear ?t - tacktrunk)
    (trunked ?g - gear)
    (trunk_lid_up ?t - tacktrunk)
    (hasp_fastened ?t - tacktrunk)
    (buckled ?b - bridle)
    (soaped ?b - bridle)
    (on_rail ?r - rug)
    (kettle_filled ?k - kettle)
    (boiling ?k - kettle)
    (radio_playing ?r - radio)
    (dehum_running ?d - dehumidifier)
    (tank_emptied ?d - dehumidifier)
  )
  (:action seize
    :parameters (?g - gear)
    :precondition (and (grabber_free) (not (trunked ?g)))
    :effect (and (gripped ?g) (not (grabber_free))))
  (:action pass_across
    :parameters (?g - gear)
    :precondition (gripped ?g)
    :effect (and (not (gripped ?g)) (grabber_free)))
  (:action lift_from_trunk
    :parameters (?g - gear ?t - tacktrunk)
    :precondition (and (grabber_free) (in_trunk ?g ?t) (trunk_lid_up ?t))
    :effect (and (gripped ?g) (not (grabber_free)) (not (in_trunk ?g ?t)) (not (trunked ?g))))
  (:action drop_in_trunk
    :parameters (?g - gear ?t - tacktrunk)
    :precondition (and (gripped ?g) (trunk_lid_up ?t))
    :effect (and (in_trunk ?g ?t) (trunked ?g) (grabber_free) (not (gripped ?g))))
  (:action raise_trunk_lid
    :parameters (?t - tacktrunk)
    :precondition (and (not (trunk_lid_up ?t)) (not (hasp_fastened ?t)))
    :effect (trunk_lid_up ?t))
  (:action shut_trunk_lid
    :parameters (?t - tacktrunk)
    :precondition (trunk_lid_up ?t)
    :effect (not (trunk_lid_up ?t)))
  (:action unfasten_hasp
    :parameters (?t - tacktrunk)
    :precondition (hasp_fastened ?t)
    :effect (not (hasp_fastened ?t)))
  (:action fasten_hasp
    :parameters (?t - tacktrunk)
    :precondition (not (hasp_fastened ?t))
    :effect (hasp_fastened ?t))
  (:action unbuckle
    :parameters (?b - bridle)
    :precondition (buckled ?b)
    :effect (not (buckled ?b)))
  (:action buckle
    :parameters (?b - bridle)
    :precondition (not (buckled ?b))
    :effect (buckled ?b))
  (:action soap_tack
    :parameters (?b - bridle)
    :precondition (and (gripped ?b) (not (soaped ?b)))
    :effect (soaped ?b))
  (:action drape_on_rail
    :parameters (?r - rug)
    :precondition (and (gripped ?r) (not (on_rail ?r)))
    :effect (and (on_rail ?r) (not (gripped ?r)) (grabber_free)))
  (:action pull_off_rail
    :parameters (?r - rug)
    :precondition (and (grabber_free) (on_rail ?r))
    :effect (and (not (on_rail ?r)) (gripped ?r) (not (grabber_free))))
  (:action fill_kettle
    :parameters (?k - kettle)
    :precondition (not (kettle_filled ?k))
    :effect (kettle_filled ?k))
  (:action boil_kettle
    :parameters (?k - kettle)
    :precondition (and (not (boiling ?k)) (kettle_filled ?k) (supply_live))
    :effect (boiling ?k))
  (:action kettle_off
    :parameters (?k - kettle)
    :precondition (boiling ?k)
    :effect (not (boiling ?k)))
  (:action radio_on
    :parameters (?r - radio)
    :precondition (and (not (radio_playing ?r)) (supply_live))
    :effect (radio_playing ?r))
  (:action radio_off
    :parameters (?r - radio)
    :precondition (radio_playing ?r)
    :effect (not (radio_playing ?r)))
  (:action power_up
    :parameters ()
    :precondition (not (supply_live))
    :effect (supply_live))
  (:action power_down
    :parameters ()
    :precondition (supply_live)
    :effect (not (supply_live)))
  (:action empty_dehum_tank
    :parameters (?d - dehumidifier)
    :precondition (not (tank_emptied ?d))
    :effect (tank_emptied ?d))
  (:action run_dehum
    :parameters (?d - dehumidifier)
    :precondition (and (not (dehum_running ?d)) (tank_emptied ?d))
    :effect (dehum_running ?d))
  (:action stop_dehum
    :parameters (?d - dehumidifier)
    :precondition (dehum_running ?d)
    :effect (not (dehum_running ?d))))
