; PDDL problem written by s3o (s3o_compile.emit)
; scene: unreachable  sha256: a06c50951869c17f33e1498a054ced7a1170e7ac875420d24d0953363ee40eec
; partition rank: 1  locations: 4  goal objects: 3
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_unreachable-k1)
  (:domain s3o_unreachable)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_start - location
    o_cup_1 - item
    o_cup_2 - item
    o_glass - item
  )
  (:init
    (robot-at l_start)
    (at o_cup_1 l_l1)
    (at o_cup_2 l_l2)
    (at o_glass l_l3)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 336)
    (= (travel l_l1 l_l3) 333)
    (= (travel l_l1 l_start) 238)
    (= (travel l_l2 l_l1) 336)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 289)
    (= (travel l_l2 l_start) 370)
    (= (travel l_l3 l_l1) 333)
    (= (travel l_l3 l_l2) 289)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_start) 352)
    (= (travel l_start l_l1) 238)
    (= (travel l_start l_l2) 370)
    (= (travel l_start l_l3) 352)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_cup_1) (inhand o_cup_2) (inhand o_glass)))
  (:metric minimize (total-cost)))
