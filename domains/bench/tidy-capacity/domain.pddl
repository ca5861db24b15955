; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL domain written by s3o (s3o_compile.emit)
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=10310, speed=0.4
(define (domain s3o_tidy_capacity)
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
