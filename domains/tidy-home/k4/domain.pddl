; PDDL domain written by s3o (s3o_compile.emit)
; scene: tidy-home  sha256: e3409352cfd19230c2a7425257a7b3d498d20d38fc499dd9c497480ef2e262d9
; partition rank: 4  locations: 4  goal objects: 4
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (domain s3o_tidy_home)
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
