; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-home  sha256: e3409352cfd19230c2a7425257a7b3d498d20d38fc499dd9c497480ef2e262d9
; partition rank: 5  locations: 6  goal objects: 4
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_tidy_home-k5)
  (:domain s3o_tidy_home)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_start - location
    o_apple - item
    o_can_blue - item
    o_can_green - item
    o_can_red - item
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_apple l_l3)
    (at o_can_blue l_l4)
    (at o_can_green l_l1)
    (at o_can_red l_l2)
    (to-collect o_can_blue)
    (to-collect o_can_green)
    (to-collect o_can_red)
    (to-place o_apple)
    (target o_apple l_l5)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 246)
    (= (travel l_l1 l_l3) 243)
    (= (travel l_l1 l_l4) 333)
    (= (travel l_l1 l_l5) 256)
    (= (travel l_l1 l_start) 278)
    (= (travel l_l2 l_l1) 246)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 279)
    (= (travel l_l2 l_l4) 288)
    (= (travel l_l2 l_l5) 210)
    (= (travel l_l2 l_start) 269)
    (= (travel l_l3 l_l1) 243)
    (= (travel l_l3 l_l2) 279)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 323)
    (= (travel l_l3 l_l5) 270)
    (= (travel l_l3 l_start) 322)
    (= (travel l_l4 l_l1) 333)
    (= (travel l_l4 l_l2) 288)
    (= (travel l_l4 l_l3) 323)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 279)
    (= (travel l_l4 l_start) 325)
    (= (travel l_l5 l_l1) 256)
    (= (travel l_l5 l_l2) 210)
    (= (travel l_l5 l_l3) 270)
    (= (travel l_l5 l_l4) 279)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_start) 276)
    (= (travel l_start l_l1) 278)
    (= (travel l_start l_l2) 269)
    (= (travel l_start l_l3) 322)
    (= (travel l_start l_l4) 325)
    (= (travel l_start l_l5) 276)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_can_blue) (inhand o_can_green) (inhand o_can_red) (placed o_apple)))
  (:metric minimize (total-cost)))
