; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-home  sha256: e3409352cfd19230c2a7425257a7b3d498d20d38fc499dd9c497480ef2e262d9
; partition rank: 2  locations: 4  goal objects: 4
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_tidy_home-k2)
  (:domain s3o_tidy_home)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_start - location
    o_apple - item
    o_can_blue - item
    o_can_green - item
    o_can_red - item
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_apple l_l1)
    (at o_can_blue l_l2)
    (at o_can_green l_l1)
    (at o_can_red l_l1)
    (to-collect o_can_blue)
    (to-collect o_can_green)
    (to-collect o_can_red)
    (to-place o_apple)
    (target o_apple l_l3)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 289)
    (= (travel l_l1 l_l3) 211)
    (= (travel l_l1 l_start) 269)
    (= (travel l_l2 l_l1) 289)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 279)
    (= (travel l_l2 l_start) 325)
    (= (travel l_l3 l_l1) 211)
    (= (travel l_l3 l_l2) 279)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_start) 276)
    (= (travel l_start l_l1) 269)
    (= (travel l_start l_l2) 325)
    (= (travel l_start l_l3) 276)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_can_blue) (inhand o_can_green) (inhand o_can_red) (placed o_apple)))
  (:metric minimize (total-cost)))
