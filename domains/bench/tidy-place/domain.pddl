; s3o bench generate: family tidy-place, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL domain written by s3o (s3o_compile.emit)
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=303, speed=0.4
(define (domain s3o_tidy_place)
  (:requirements :strips :typing :action-costs)
  (:types location item)
  (:predicates
    (robot-at ?l - location)
    (at ?o - item ?l - location)
    (inhand ?o - item)
    (to-collect ?o - item)
    (to-place ?o - item)
    (target ?o - item ?l - location)
    (hand-empty)
    (holding ?o - item)
    (placed ?o - item))
  (:functions
    (travel ?from ?to - location) - number
    (total-cost) - number)
  (:action goto
    :parameters (?from ?to - location)
    :precondition (robot-at ?from)
    :effect (and (not (robot-at ?from)) (robot-at ?to) (increase (total-cost) (travel ?from ?to))))
  (:action pickup
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (at ?o ?l) (to-collect ?o) (hand-empty))
    :effect (and (not (at ?o ?l)) (inhand ?o) (increase (total-cost) 50)))
  (:action pick
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (at ?o ?l) (to-place ?o) (hand-empty))
    :effect (and (not (at ?o ?l)) (not (hand-empty)) (holding ?o) (increase (total-cost) 50)))
  (:action place
    :parameters (?o - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?o) (target ?o ?l))
    :effect (and (not (holding ?o)) (hand-empty) (placed ?o) (increase (total-cost) 50))))
