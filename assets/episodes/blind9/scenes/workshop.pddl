; A bike workshop: the claw passes tools, spares, fluids and clothing, works the padlocked parts cabinet, clamps bikes in the repair stand, pumps tyres from the compressor, oils chains, charges the e-bike battery on its dock, and works the work lamp and the roller door.
(define (domain bike_workshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    kit partscabinet bicycle workstand ebattery worklamp rollerdoor - object
    tool spare fluid clothing - kit
  )
  (:predicates
    (claw_empty)
    (air_on)
    (gripping ?k - kit)
    (in_bin ?k - kit ?b - partscabinet)
    (binned ?k - kit)
    (bin_open ?b - partscabinet)
    (bin_padlocked ?b - partscabinet)
    (clamped ?c - bicycle ?w - workstand)
    (on_stand ?c - bicycle)
    (stand_occupied ?w - workstand)
    (inflated ?c - bicycle)
    (oiled ?c - bicycle)
    (docked ?e - ebattery)
    (charging ?e - ebattery)
    (lamp_bright ?l - worklamp)
    (door_up ?d - rollerdoor)
  )
  (:action grab_kit
    :parameters (?k - kit)
    :precondition (and (claw_empty) (not (binned ?k)))
    :effect (and (gripping ?k) (not (claw_empty))))
  (:action pass_kit
    :parameters (?k - kit)
    :precondition (gripping ?k)
    :effect (and (not (gripping ?k)) (claw_empty)))
  (:action take_from_bin
    :parameters (?k - kit ?b - partscabinet)
    :precondition (and (claw_empty) (in_bin ?k ?b) (bin_open ?b))
    :effect (and (gripping ?k) (not (claw_empty)) (not (in_bin ?k ?b)) (not (binned ?k))))
  (:action put_in_bin
    :parameters (?k - kit ?b - partscabinet)
    :precondition (and (gripping ?k) (bin_open ?b))
    :effect (and (in_bin ?k ?b) (binned ?k) (claw_empty) (not (gripping ?k))))
  (:action open_bin
    :parameters (?b - partscabinet)
    :precondition (and (not (bin_open ?b)) (not (bin_padlocked ?b)))
    :effect (bin_open ?b))
  (:action close_bin
    :parameters (?b - partscabinet)
    :precondition (bin_open ?b)
    :effect (not (bin_open ?b)))
  (:action unpadlock_bin
    :parameters (?b - partscabinet)
    :precondition (bin_padlocked ?b)
    :effect (not (bin_padlocked ?b)))
  (:action padlock_bin
    :parameters (?b - partscabinet)
    :precondition (not (bin_padlocked ?b))
    :effect (bin_padlocked ?b))
  (:action mount_bike
    :parameters (?c - bicycle ?w - workstand)
    :precondition (and (not (on_stand ?c)) (not (stand_occupied ?w)))
    :effect (and (clamped ?c ?w) (on_stand ?c) (stand_occupied ?w)))
  (:action release_bike
    :parameters (?c - bicycle ?w - workstand)
    :precondition (clamped ?c ?w)
    :effect (and (not (clamped ?c ?w)) (not (on_stand ?c)) (not (stand_occupied ?w))))
  (:action compressor_start
    :parameters ()
    :precondition (not (air_on))
    :effect (air_on))
  (:action compressor_stop
    :parameters ()
    :precondition (air_on)
    :effect (not (air_on)))
  (:action inflate
    :parameters (?c - bicycle)
    :precondition (and (air_on) (not (inflated ?c)))
    :effect (inflated ?c))
  (:action oil_chain
    :parameters (?c - bicycle ?f - fluid)
    :precondition (and (gripping ?f) (on_stand ?c) (not (oiled ?c)))
    :effect (oiled ?c))
  (:action dock_battery
    :parameters (?e - ebattery)
    :precondition (not (docked ?e))
    :effect (docked ?e))
  (:action undock_battery
    :parameters (?e - ebattery)
    :precondition (and (docked ?e) (not (charging ?e)))
    :effect (not (docked ?e)))
  (:action charge_battery
    :parameters (?e - ebattery)
    :precondition (and (docked ?e) (not (charging ?e)))
    :effect (charging ?e))
  (:action unplug_battery
    :parameters (?e - ebattery)
    :precondition (charging ?e)
    :effect (not (charging ?e)))
  (:action worklamp_on
    :parameters (?l - worklamp)
    :precondition (not (lamp_bright ?l))
    :effect (lamp_bright ?l))
  (:action worklamp_off
    :parameters (?l - worklamp)
    :precondition (lamp_bright ?l)
    :effect (not (lamp_bright ?l)))
  (:action raise_door
    :parameters (?d - rollerdoor)
    :precondition (not (door_up ?d))
    :effect (door_up ?d))
  (:action lower_door
    :parameters (?d - rollerdoor)
    :precondition (door_up ?d)
    :effect (not (door_up ?d))))
