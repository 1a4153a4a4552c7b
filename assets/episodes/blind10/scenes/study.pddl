; A home office: the arm passes stationery, paperwork and gadgets, works the lockable desk pedestal, staples and shreds paperwork, and works the desk's power strip, the inkjet printer and its paper tray, the shredder's bin, the desk lamp, the roller blind and the sit-stand desk.
(define (domain home_study)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    deskitem drawerunit printer shredder desklamp rollerblind standingdesk - object
    stationery paperwork gadget - deskitem
  )
  (:predicates
    (gripper_free)
    (desk_power)
    (in_gripper ?d - deskitem)
    (in_drawer ?d - deskitem ?c - drawerunit)
    (filed ?d - deskitem)
    (drawer_out ?c - drawerunit)
    (drawer_locked ?c - drawerunit)
    (stapled ?p - paperwork)
    (shredded ?p - paperwork)
    (printer_on ?r - printer)
    (paper_in ?r - printer)
    (printing ?r - printer)
    (bin_full ?s - shredder)
    (lamp_lit ?l - desklamp)
    (blind_up ?b - rollerblind)
    (desk_raised ?k - standingdesk)
  )
  (:action take_item
    :parameters (?d - deskitem)
    :precondition (and (gripper_free) (not (filed ?d)))
    :effect (and (in_gripper ?d) (not (gripper_free))))
  (:action give_item
    :parameters (?d - deskitem)
    :precondition (in_gripper ?d)
    :effect (and (not (in_gripper ?d)) (gripper_free)))
  (:action retrieve_from_drawer
    :parameters (?d - deskitem ?c - drawerunit)
    :precondition (and (gripper_free) (in_drawer ?d ?c) (drawer_out ?c))
    :effect (and (in_gripper ?d) (not (gripper_free)) (not (in_drawer ?d ?c)) (not (filed ?d))))
  (:action file_in_drawer
    :parameters (?d - deskitem ?c - drawerunit)
    :precondition (and (in_gripper ?d) (drawer_out ?c))
    :effect (and (in_drawer ?d ?c) (filed ?d) (gripper_free) (not (in_gripper ?d))))
  (:action pull_drawer
    :parameters (?c - drawerunit)
    :precondition (and (not (drawer_out ?c)) (not (drawer_locked ?c)))
    :effect (drawer_out ?c))
  (:action push_drawer
    :parameters (?c - drawerunit)
    :precondition (drawer_out ?c)
    :effect (not (drawer_out ?c)))
  (:action unlock_drawer
    :parameters (?c - drawerunit)
    :precondition (drawer_locked ?c)
    :effect (not (drawer_locked ?c)))
  (:action lock_drawer
    :parameters (?c - drawerunit)
    :precondition (not (drawer_locked ?c))
    :effect (drawer_locked ?c))
  (:action staple_papers
    :parameters (?p - paperwork)
    :precondition (and (in_gripper ?p) (not (stapled ?p)))
    :effect (stapled ?p))
  (:action shred_papers
    :parameters (?p - paperwork ?s - shredder)
    :precondition (and (in_gripper ?p) (desk_power) (not (bin_full ?s)))
    :effect (and (shredded ?p) (not (in_gripper ?p)) (gripper_free)))
  (:action empty_shredder
    :parameters (?s - shredder)
    :precondition (bin_full ?s)
    :effect (not (bin_full ?s)))
  (:action printer_power_on
    :parameters (?r - printer)
    :precondition (and (desk_power) (not (printer_on ?r)))
    :effect (printer_on ?r))
  (:action printer_power_off
    :parameters (?r - printer)
    :precondition (printer_on ?r)
    :effect (not (printer_on ?r)))
  (:action load_paper
    :parameters (?r - printer)
    :precondition (not (paper_in ?r))
    :effect (paper_in ?r))
  (:action start_print
    :parameters (?r - printer)
    :precondition (and (printer_on ?r) (paper_in ?r) (not (printing ?r)))
    :effect (printing ?r))
  (:action cancel_print
    :parameters (?r - printer)
    :precondition (printing ?r)
    :effect (not (printing ?r)))
  (:action strip_on
    :parameters ()
    :precondition (not (desk_power))
    :effect (desk_power))
  (:action strip_off
    :parameters ()
    :precondition (desk_power)
    :effect (not (desk_power)))
  (:action lamp_on
    :parameters (?l - desklamp)
    :precondition (and (desk_power) (not (lamp_lit ?l)))
    :effect (lamp_lit ?l))
  (:action lamp_off
    :parameters (?l - desklamp)
    :precondition (lamp_lit ?l)
    :effect (not (lamp_lit ?l)))
  (:action raise_blind
    :parameters (?b - rollerblind)
    :precondition (not (blind_up ?b))
    :effect (blind_up ?b))
  (:action lower_blind
    :parameters (?b - rollerblind)
    :precondition (blind_up ?b)
    :effect (not (blind_up ?b)))
  (:action raise_desk
    :parameters (?k - standingdesk)
    :precondition (and (desk_power) (not (desk_raised ?k)))
    :effect (desk_raised ?k))
  (:action lower_desk
    :parameters (?k - standingdesk)
    :precondition (and (desk_power) (desk_raised ?k))
    :effect (not (desk_raised ?k))))
