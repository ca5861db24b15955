; PDDL domain written by s3o (s3o_compile.emit)
; scene: bus-tables  sha256: 235ee3f3a0c43e9631e577f469d90190175a1cb268d3281dfd27e8eeb129fa8e
; partition rank: 1  locations: 7  goal objects: 7
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (domain s3o_bus_tables)
  (:requirements :strips :typing :action-costs)
  (:types location item level)
  (:predicates
    (robot-at ?l - location)
    (at ?o - item ?l - location)
    (inhand ?o - item)
    (bin-level ?n - level)
    (succ ?n ?m - level)
    (empty-level ?n - level)
    (drop-off ?l - location))
  (:functions
    (travel ?from ?to - location) - number
    (total-cost) - number)
  (:action goto
    :parameters (?from ?to - location)
    :precondition (robot-at ?from)
    :effect (and (not (robot-at ?from)) (robot-at ?to) (increase (total-cost) (travel ?from ?to))))
  (:action pickup
    :parameters (?o - item ?l - location ?n ?m - level)
    :precondition (and (robot-at ?l) (at ?o ?l) (bin-level ?n) (succ ?n ?m))
    :effect (and (not (at ?o ?l)) (inhand ?o) (not (bin-level ?n)) (bin-level ?m) (increase (total-cost) 50)))
  (:action unload
    :parameters (?l - location ?n ?z - level)
    :precondition (and (robot-at ?l) (drop-off ?l) (bin-level ?n) (empty-level ?z))
    :effect (and (not (bin-level ?n)) (bin-level ?z) (increase (total-cost) 50))))
